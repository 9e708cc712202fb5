set terminal pngcairo size 1100,800 font 'sans,11' noenhanced
set datafile separator ','
set key autotitle columnhead
set grid
set xlabel 't (s)'
if (!exists('twbmr_figures')) twbmr_figures = ''
set output twbmr_figures.'fig3_balance.png'
set xlabel 't (s)'
unset title
set multiplot layout 2,1 title 'Balancing from alpha(0) = 1 rad'
set ylabel 'position error (m)'
plot 'data/balance.csv' using 1:13 with lines lw 2 title 'e_x', 'data/balance.csv' using 1:14 with lines lw 2 title 'e_y'
set ylabel 'v (m/s), alpha (rad)'
plot 'data/balance.csv' using 1:6 with lines lw 2 title 'v (m/s)', 'data/balance.csv' using 1:5 with lines lw 2 title 'alpha (rad)'
unset multiplot
set output twbmr_figures.'fig4_track.png'
set xlabel 't (s)'
unset title
set multiplot layout 2,2 title 'Tracking a 1 m/s line from (-1, -1)'
set xlabel 'x (m)'
set ylabel 'y (m)'
set title 'path'
plot 'data/track.csv' using 2:3 with lines lw 2 title 'robot', 'data/track.csv' using 16:17 with lines lw 2 dt 2 title 'reference'
set xlabel 't (s)'
set ylabel 'error (m, rad)'
set title 'errors'
plot 'data/track.csv' using 1:13 with lines lw 2 title 'e_x (m)', 'data/track.csv' using 1:14 with lines lw 2 title 'e_y (m)', 'data/track.csv' using 1:15 with lines lw 2 title 'e_beta (rad)'
set ylabel 'v (m/s)'
set title 'speed'
plot 'data/track.csv' using 1:6 with lines lw 2 title 'v'
set ylabel 'alpha (rad)'
set title 'tilt'
plot 'data/track.csv' using 1:5 with lines lw 2 title 'alpha'
unset multiplot
set output twbmr_figures.'fig5_disturbance.png'
set xlabel 't (s)'
unset title
set multiplot layout 2,1 title 'Fig. 5: tracking under d = 1 sin(40 t) on u1'
set ylabel 'alpha (rad)'
plot 'data/robust_dist.csv' using 1:5 with lines lw 2 title 'alpha, robust_dist', 'data/track.csv' using 1:5 with lines lw 2 title 'alpha, nominal'
set ylabel 'beta (rad)'
plot 'data/robust_dist.csv' using 1:4 with lines lw 2 title 'beta, robust_dist', 'data/track.csv' using 1:4 with lines lw 2 title 'beta, nominal'
unset multiplot
set output twbmr_figures.'fig6_payload.png'
set xlabel 't (s)'
unset title
set multiplot layout 2,1 title 'Fig. 6: d = 1 sin(40 t) on u1 and m_p = 33 kg'
set ylabel 'alpha (rad)'
plot 'data/robust_payload.csv' using 1:5 with lines lw 2 title 'alpha, robust_payload', 'data/track.csv' using 1:5 with lines lw 2 title 'alpha, nominal'
set ylabel 'beta (rad)'
plot 'data/robust_payload.csv' using 1:4 with lines lw 2 title 'beta, robust_payload', 'data/track.csv' using 1:4 with lines lw 2 title 'beta, nominal'
unset multiplot
set output twbmr_figures.'fig7_compare.png'
set xlabel 't (s)'
unset title
set multiplot layout 2,2 title 'FTSMC against HSMC, alpha(0) = 1 rad, beta(0) = 0.5236 rad'
set ylabel 'alpha (rad)'
set title 'no disturbance'
plot 'data/compare.csv' using 1:5 with lines lw 2 title 'FTSMC', 'data/compare_hsmc.csv' using 1:5 with lines lw 2 title 'HSMC'
set title 'd = 0.5 sin(20 t) on u1'
plot 'data/compare_dist.csv' using 1:5 with lines lw 2 title 'FTSMC', 'data/compare_dist_hsmc.csv' using 1:5 with lines lw 2 title 'HSMC'
set ylabel 'beta (rad)'
set title 'no disturbance'
plot 'data/compare.csv' using 1:4 with lines lw 2 title 'FTSMC', 'data/compare_hsmc.csv' using 1:4 with lines lw 2 title 'HSMC'
set title 'd = 0.5 sin(20 t) on u1'
plot 'data/compare_dist.csv' using 1:4 with lines lw 2 title 'FTSMC', 'data/compare_dist_hsmc.csv' using 1:4 with lines lw 2 title 'HSMC'
unset multiplot
set output twbmr_figures.'torques.png'
set xlabel 't (s)'
unset title
set multiplot layout 2,2 title 'Wheel torques'
set ylabel 'torque (N m)'
set title 'balance'
plot 'data/balance.csv' using 1:11 with lines lw 0.5 title 'T_L', 'data/balance.csv' using 1:12 with lines lw 0.5 title 'T_R'
set title 'balance, first 0.5 s'
set xrange [0:0.5]
plot 'data/balance.csv' using 1:11 with lines lw 0.5 title 'T_L', 'data/balance.csv' using 1:12 with lines lw 0.5 title 'T_R'
set xrange [*:*]
set title 'track'
plot 'data/track.csv' using 1:11 with lines lw 0.5 title 'T_L', 'data/track.csv' using 1:12 with lines lw 0.5 title 'T_R'
set title 'track, first 0.5 s'
set xrange [0:0.5]
plot 'data/track.csv' using 1:11 with lines lw 0.5 title 'T_L', 'data/track.csv' using 1:12 with lines lw 0.5 title 'T_R'
set xrange [*:*]
unset multiplot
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
set arrow from 18400, graph 0 to 18400, graph 1 nohead dt 2 lc rgb 'gray40'
set label 'heading' at 18400, graph 0.8999999999999999 offset 0.5, 0 font ',9'
set arrow from 19168, graph 0 to 19168, graph 1 nohead dt 2 lc rgb 'gray40'
set label 'kinematic' at 19168, graph 0.84 offset 0.5, 0 font ',9'
set arrow from 22068, graph 0 to 22068, graph 1 nohead dt 2 lc rgb 'gray40'
set label 'robust_polish' at 22068, graph 0.78 offset 0.5, 0 font ',9'
plot 'history.csv' using 1:5 every ::1 with lines lw 2 title 'best so far (resets at each stage)'
unset logscale y
unset arrow
unset label
set output twbmr_figures.'scenario_robust_dist_balance.png'
set xlabel 't (s)'
unset title
set multiplot layout 3,1 title 'Scenario robust_dist_balance'
set ylabel 'error (m, rad)'
plot 'data/robust_dist_balance.csv' using 1:13 with lines lw 2 title 'e_x (m)', 'data/robust_dist_balance.csv' using 1:14 with lines lw 2 title 'e_y (m)', 'data/robust_dist_balance.csv' using 1:15 with lines lw 2 title 'e_beta (rad)'
set ylabel 'v (m/s), alpha (rad)'
plot 'data/robust_dist_balance.csv' using 1:6 with lines lw 2 title 'v (m/s)', 'data/robust_dist_balance.csv' using 1:5 with lines lw 2 title 'alpha (rad)'
set ylabel 'torque (N m)'
plot 'data/robust_dist_balance.csv' using 1:11 with lines lw 0.5 title 'T_L', 'data/robust_dist_balance.csv' using 1:12 with lines lw 0.5 title 'T_R'
unset multiplot
set output twbmr_figures.'scenario_robust_payload_balance.png'
set xlabel 't (s)'
unset title
set multiplot layout 3,1 title 'Scenario robust_payload_balance'
set ylabel 'error (m, rad)'
plot 'data/robust_payload_balance.csv' using 1:13 with lines lw 2 title 'e_x (m)', 'data/robust_payload_balance.csv' using 1:14 with lines lw 2 title 'e_y (m)', 'data/robust_payload_balance.csv' using 1:15 with lines lw 2 title 'e_beta (rad)'
set ylabel 'v (m/s), alpha (rad)'
plot 'data/robust_payload_balance.csv' using 1:6 with lines lw 2 title 'v (m/s)', 'data/robust_payload_balance.csv' using 1:5 with lines lw 2 title 'alpha (rad)'
set ylabel 'torque (N m)'
plot 'data/robust_payload_balance.csv' using 1:11 with lines lw 0.5 title 'T_L', 'data/robust_payload_balance.csv' using 1:12 with lines lw 0.5 title 'T_R'
unset multiplot
set output twbmr_figures.'fronts.png'
set xlabel 'alpha overshoot bound (rad)'
set ylabel 'fastest settling within the bound (s)'
set title 'Overshoot fronts, re-tuned under each per-wheel torque limit'
set key top right
plot 'pareto/sweep.csv' using 1:7 with linespoints lw 2 pt 7 title 'no torque limit', 'pareto_torque_200/sweep.csv' using 1:7 with linespoints lw 2 pt 7 title '200 N m per wheel', 'pareto_torque_100/sweep.csv' using 1:7 with linespoints lw 2 pt 7 title '100 N m per wheel', 'pareto_torque_50/sweep.csv' using 1:7 with linespoints lw 2 pt 7 title '50 N m per wheel'
