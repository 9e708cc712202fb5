set terminal pngcairo size 1100,800 font 'sans,11' noenhanced
set datafile separator ','
set key autotitle columnhead
set grid
set xlabel 't (s)'
if (!exists('twbmr_figures')) twbmr_figures = ''
set output twbmr_figures.'fit.png'
set xrange [0:4]
set multiplot layout 2,2 title 'Logged signals against open-loop re-simulation (segments from the logged state)'
set ylabel 'v (m/s)'
plot 'data/fit.csv' using 1:2 with points pt 7 ps 0.2 lc rgb 'gray50' title 'logged', '' using 1:6 with lines lw 2 title 'identified plant', '' using 1:10 with lines lw 1 dt 2 title 'nominal plant'
set ylabel 'alpha (rad)'
plot 'data/fit.csv' using 1:3 with points pt 7 ps 0.2 lc rgb 'gray50' title 'logged', '' using 1:7 with lines lw 2 title 'identified plant', '' using 1:11 with lines lw 1 dt 2 title 'nominal plant'
set ylabel 'alpha_dot (rad/s)'
plot 'data/fit.csv' using 1:4 with points pt 7 ps 0.2 lc rgb 'gray50' title 'logged', '' using 1:8 with lines lw 2 title 'identified plant', '' using 1:12 with lines lw 1 dt 2 title 'nominal plant'
set ylabel 'beta_dot (rad/s)'
plot 'data/fit.csv' using 1:5 with points pt 7 ps 0.2 lc rgb 'gray50' title 'logged', '' using 1:9 with lines lw 2 title 'identified plant', '' using 1:13 with lines lw 1 dt 2 title 'nominal plant'
unset multiplot
