set terminal pngcairo size 1100,800 font 'sans,11' noenhanced
set datafile separator ','
set key autotitle columnhead
set grid
set xlabel 't (s)'
set output 'sweep.png'
set xlabel 'alpha overshoot (rad)'
set ylabel 'settling time (s)'
set offsets 0, 0.1, 0, 0
set title 'Trade-off found by re-tuning with each overshoot bound'
plot 'sweep.csv' using 5:4 with points pt 7 ps 1.5 title 'the set tuned for each bound (labelled)', '' using 5:4:(sprintf('%.2f', $1)) with labels offset 1,1 notitle, '' using 1:7 with steps lw 2 title 'front: fastest set of the sweep within the bound'
