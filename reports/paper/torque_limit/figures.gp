set terminal pngcairo size 1100,800 font 'sans,11' noenhanced
set datafile separator ','
set key autotitle columnhead
set grid
set xlabel 't (s)'
set output 'sweep.png'
set logscale x
set xlabel 'per-wheel torque limit (N m)'
set ylabel 'settling time (s)'
set title 'Re-tuned at each torque limit: settling from alpha(0) = 1 rad'
plot 'sweep.csv' using 1:4 with linespoints lw 2 pt 7 title 'settle_all', 2.95 with lines dt 2 title 'target'
