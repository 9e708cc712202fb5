set terminal pngcairo size 1100,800 font 'sans,11' noenhanced
set datafile separator ','
set key autotitle columnhead
set grid
set xlabel 't (s)'
if (!exists('twbmr_figures')) twbmr_figures = ''
set output twbmr_figures.'fronts.png'
set xlabel 'alpha overshoot bound (rad)'
set ylabel 'fastest settling within the bound (s)'
set title 'Overshoot fronts, re-tuned under each per-wheel torque limit'
set key top right
plot 'pareto/sweep.csv' using 1:7 with linespoints lw 2 pt 7 title 'no torque limit', 'pareto_torque_200/sweep.csv' using 1:7 with linespoints lw 2 pt 7 title '200 N m per wheel', 'pareto_torque_100/sweep.csv' using 1:7 with linespoints lw 2 pt 7 title '100 N m per wheel', 'pareto_torque_50/sweep.csv' using 1:7 with linespoints lw 2 pt 7 title '50 N m per wheel'
