set terminal pngcairo size 1100,800 font 'sans,11' noenhanced
set datafile separator ','
set key autotitle columnhead
set grid
set xlabel 't (s)'
if (!exists('twbmr_figures')) twbmr_figures = ''
set output twbmr_figures.'sweep.png'
set logscale x
set xlabel 'per-wheel torque limit (N m)'
set ylabel 'settling time (s)'
set title 'Re-tuned at each torque limit: settling from alpha(0) = 1 rad'
plot 'sweep.csv' using 1:(strcol(4) eq 'inf' ? 1/0 : $4) with linespoints lw 2 pt 7 title 'settle_all', '' using 1:(strcol(4) eq 'inf' ? 10 : 1/0) with points pt 6 ps 2 lc rgb 'red' title 'never settles (drawn at the end of the run, 10 s)', 2.95 with lines dt 2 title 'target'
