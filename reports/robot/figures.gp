set terminal pngcairo size 1100,800 font 'sans,11' noenhanced
set datafile separator ','
set key autotitle columnhead
set grid
set xlabel 't (s)'
if (!exists('twbmr_figures')) twbmr_figures = ''
set output twbmr_figures.'convergence.png'
set xlabel 't (s)'
unset title
set datafile separator ','
set logscale y
set xlabel 'evaluation'
set ylabel 'best cost so far'
set title 'Tuning convergence, stage by stage'
set arrow from 0, graph 0 to 0, graph 1 nohead dt 2 lc rgb 'gray40'
set label 'balancing' at 0, graph 0.96 offset 0.5, 0 font ',9'
set arrow from 10800, graph 0 to 10800, graph 1 nohead dt 2 lc rgb 'gray40'
set label 'nominal' at 10800, graph 0.8999999999999999 offset 0.5, 0 font ',9'
set arrow from 18600, graph 0 to 18600, graph 1 nohead dt 2 lc rgb 'gray40'
set label 'robust' at 18600, graph 0.84 offset 0.5, 0 font ',9'
plot 'history.csv' using 1:5 every ::1 with lines lw 2 title 'best so far (resets at each stage)'
unset logscale y
unset arrow
unset label
set output twbmr_figures.'scenario_balance.png'
set xlabel 't (s)'
unset title
set multiplot layout 3,1 title 'Scenario balance'
set ylabel 'error (m, rad)'
plot 'data/balance.csv' using 1:13 with lines lw 2 title 'e_x (m)', 'data/balance.csv' using 1:14 with lines lw 2 title 'e_y (m)', 'data/balance.csv' using 1:15 with lines lw 2 title 'e_beta (rad)'
set ylabel 'v (m/s), alpha (rad)'
plot 'data/balance.csv' using 1:6 with lines lw 2 title 'v (m/s)', 'data/balance.csv' using 1:5 with lines lw 2 title 'alpha (rad)'
set ylabel 'torque (N m)'
plot 'data/balance.csv' using 1:11 with lines lw 0.5 title 'T_L', 'data/balance.csv' using 1:12 with lines lw 0.5 title 'T_R'
unset multiplot
set output twbmr_figures.'scenario_track.png'
set xlabel 't (s)'
unset title
set multiplot layout 3,1 title 'Scenario track'
set ylabel 'error (m, rad)'
plot 'data/track.csv' using 1:13 with lines lw 2 title 'e_x (m)', 'data/track.csv' using 1:14 with lines lw 2 title 'e_y (m)', 'data/track.csv' using 1:15 with lines lw 2 title 'e_beta (rad)'
set ylabel 'v (m/s), alpha (rad)'
plot 'data/track.csv' using 1:6 with lines lw 2 title 'v (m/s)', 'data/track.csv' using 1:5 with lines lw 2 title 'alpha (rad)'
set ylabel 'torque (N m)'
plot 'data/track.csv' using 1:11 with lines lw 0.5 title 'T_L', 'data/track.csv' using 1:12 with lines lw 0.5 title 'T_R'
unset multiplot
set output twbmr_figures.'scenario_disturbed.png'
set xlabel 't (s)'
unset title
set multiplot layout 3,1 title 'Scenario disturbed'
set ylabel 'error (m, rad)'
plot 'data/disturbed.csv' using 1:13 with lines lw 2 title 'e_x (m)', 'data/disturbed.csv' using 1:14 with lines lw 2 title 'e_y (m)', 'data/disturbed.csv' using 1:15 with lines lw 2 title 'e_beta (rad)'
set ylabel 'v (m/s), alpha (rad)'
plot 'data/disturbed.csv' using 1:6 with lines lw 2 title 'v (m/s)', 'data/disturbed.csv' using 1:5 with lines lw 2 title 'alpha (rad)'
set ylabel 'torque (N m)'
plot 'data/disturbed.csv' using 1:11 with lines lw 0.5 title 'T_L', 'data/disturbed.csv' using 1:12 with lines lw 0.5 title 'T_R'
unset multiplot
