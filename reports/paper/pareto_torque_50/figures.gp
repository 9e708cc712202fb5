set terminal pngcairo size 1100,800 font 'sans,11' noenhanced
set datafile separator ','
set key autotitle columnhead
set grid
set xlabel 't (s)'
if (!exists('twbmr_figures')) twbmr_figures = ''
set output twbmr_figures.'sweep.png'
set xlabel 'alpha overshoot (rad)'
set ylabel 'settling time (s)'
set offsets 0, 0.1, 0.5, 0.5
set title 'Trade-off found by re-tuning with each overshoot bound, from alpha(0) = 1 rad'
plot 'sweep.csv' using 5:(strcol(4) eq 'inf' ? 1/0 : $4) with points pt 7 ps 1.5 title 'the set tuned for each bound (labelled)', '' using 5:(strcol(4) eq 'inf' ? 10 : 1/0) with points pt 6 ps 2 lc rgb 'red' title 'never settles (drawn at the end of the run, 10 s)', '' using 5:(strcol(4) eq 'inf' ? 10 : $4):(int($0) % 2 ? '' : sprintf('%.2f', $1)) with labels offset 1,1 notitle, '' using 5:(strcol(4) eq 'inf' ? 10 : $4):(int($0) % 2 ? sprintf('%.2f', $1) : '') with labels offset 1,-1 notitle, '' using 1:7 with steps lw 2 title 'front: fastest set of the sweep within the bound'
