set terminal pngcairo size 1100,800 font 'sans,11' noenhanced
set datafile separator ','
set key autotitle columnhead
set grid
set xlabel 't (s)'
set output 'sweep.png'
set xlabel 'alpha overshoot (rad)'
set ylabel 'settling time (s)'
set title 'Trade-off found by re-tuning with each overshoot bound'
plot 'sweep.csv' using 5:4 with linespoints lw 2 pt 7 title 'tuned sets', '' using 5:4:(sprintf('%.2f', $1)) with labels offset 1,1 notitle
