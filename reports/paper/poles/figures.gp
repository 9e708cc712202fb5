set terminal pngcairo size 1100,800 font 'sans,11' noenhanced
set datafile separator ','
set key autotitle columnhead
set grid
set xlabel 't (s)'
if (!exists('twbmr_figures')) twbmr_figures = ''
set output twbmr_figures.'tilt.png'
set multiplot layout 2,1 title 'Linear designs of the balancing loop (twbmr poles, grid step 0.5 /s)'
set xlabel 'initial tilt alpha(0) (rad)'
set yrange [0:*]
set ylabel 'settling time (s)'
set title 'Fastest design with overshoot <= 0.4 x the tilt (bands scaled with the tilt)'
plot 'tilt.csv' using 1:2 with linespoints lw 2 pt 7 title 'fastest design from this tilt', 3 with lines dt 2 title 'paper: about 3 s'
set ylabel 'overshoot / tilt'
set title 'The small-tilt optimum started from larger tilts (missing where it falls)'
plot 'tilt.csv' using 1:9 with linespoints lw 2 pt 5 title 'small-tilt optimum', 0.4 with lines dt 2 title 'bound'
unset multiplot
