set terminal pngcairo size 1100,800 font 'sans,11' noenhanced
set datafile separator ','
set key autotitle columnhead
set grid
set xlabel 't (s)'
if (!exists('twbmr_figures')) twbmr_figures = ''
set output twbmr_figures.'envelope_balance.png'
set multiplot layout 2,1 title 'balance: 5-95 % of the samples and the nominal run'
set ylabel 'alpha (rad)'
plot 'envelope_balance.csv' using 1:3:5 with filledcurves fc rgb '#c6dbef' title '5-95 %', 'envelope_balance.csv' using 1:4 with lines lw 2 lc rgb '#2171b5' title 'median', 'envelope_balance.csv' using 1:2 with lines lw 2 lc rgb 'black' title 'nominal'
set ylabel 'e_x (m)'
plot 'envelope_balance.csv' using 1:7:9 with filledcurves fc rgb '#fdd0a2' title '5-95 %', 'envelope_balance.csv' using 1:8 with lines lw 2 lc rgb '#d94801' title 'median', 'envelope_balance.csv' using 1:6 with lines lw 2 lc rgb 'black' title 'nominal'
unset multiplot
set output twbmr_figures.'envelope_track.png'
set multiplot layout 2,1 title 'track: 5-95 % of the samples and the nominal run'
set ylabel 'alpha (rad)'
plot 'envelope_track.csv' using 1:3:5 with filledcurves fc rgb '#c6dbef' title '5-95 %', 'envelope_track.csv' using 1:4 with lines lw 2 lc rgb '#2171b5' title 'median', 'envelope_track.csv' using 1:2 with lines lw 2 lc rgb 'black' title 'nominal'
set ylabel 'e_x (m)'
plot 'envelope_track.csv' using 1:7:9 with filledcurves fc rgb '#fdd0a2' title '5-95 %', 'envelope_track.csv' using 1:8 with lines lw 2 lc rgb '#d94801' title 'median', 'envelope_track.csv' using 1:6 with lines lw 2 lc rgb 'black' title 'nominal'
unset multiplot
set output twbmr_figures.'envelope_disturbed.png'
set multiplot layout 2,1 title 'disturbed: 5-95 % of the samples and the nominal run'
set ylabel 'alpha (rad)'
plot 'envelope_disturbed.csv' using 1:3:5 with filledcurves fc rgb '#c6dbef' title '5-95 %', 'envelope_disturbed.csv' using 1:4 with lines lw 2 lc rgb '#2171b5' title 'median', 'envelope_disturbed.csv' using 1:2 with lines lw 2 lc rgb 'black' title 'nominal'
set ylabel 'e_x (m)'
plot 'envelope_disturbed.csv' using 1:7:9 with filledcurves fc rgb '#fdd0a2' title '5-95 %', 'envelope_disturbed.csv' using 1:8 with lines lw 2 lc rgb '#d94801' title 'median', 'envelope_disturbed.csv' using 1:6 with lines lw 2 lc rgb 'black' title 'nominal'
unset multiplot
set output twbmr_figures.'settling_histogram.png'
set xlabel 'settle_all (s)'
set ylabel 'samples'
set style fill solid 0.6
set boxwidth 0.09
plot 'samples.csv' using (strcol(2) eq 'balance' && strcol(15) eq 'completed' ? 0.1*floor($36/0.1)+0.05 : 1/0):(1) smooth frequency with boxes title 'balance', 'samples.csv' using (strcol(2) eq 'track' && strcol(15) eq 'completed' ? 0.1*floor($36/0.1)+0.05 : 1/0):(1) smooth frequency with boxes title 'track', 'samples.csv' using (strcol(2) eq 'disturbed' && strcol(15) eq 'completed' ? 0.1*floor($36/0.1)+0.05 : 1/0):(1) smooth frequency with boxes title 'disturbed'
set xlabel 't (s)'
set output twbmr_figures.'settling_vs_parameters.png'
set multiplot layout 4,3 title 'settle_all against each drawn parameter'
set ylabel 'settle_all (s)'
set format x '%.3g'
set xtics rotate by 30 right
set key off
set xlabel 'm_p'
plot 'samples.csv' using (strcol(2) eq 'balance' ? $3 : 1/0):36 with points pt 7 ps 0.4 title 'balance', 'samples.csv' using (strcol(2) eq 'track' ? $3 : 1/0):36 with points pt 7 ps 0.4 title 'track', 'samples.csv' using (strcol(2) eq 'disturbed' ? $3 : 1/0):36 with points pt 7 ps 0.4 title 'disturbed'
set xlabel 'J'
plot 'samples.csv' using (strcol(2) eq 'balance' ? $4 : 1/0):36 with points pt 7 ps 0.4 title 'balance', 'samples.csv' using (strcol(2) eq 'track' ? $4 : 1/0):36 with points pt 7 ps 0.4 title 'track', 'samples.csv' using (strcol(2) eq 'disturbed' ? $4 : 1/0):36 with points pt 7 ps 0.4 title 'disturbed'
set xlabel 'I_B'
plot 'samples.csv' using (strcol(2) eq 'balance' ? $5 : 1/0):36 with points pt 7 ps 0.4 title 'balance', 'samples.csv' using (strcol(2) eq 'track' ? $5 : 1/0):36 with points pt 7 ps 0.4 title 'track', 'samples.csv' using (strcol(2) eq 'disturbed' ? $5 : 1/0):36 with points pt 7 ps 0.4 title 'disturbed'
set xlabel 'c'
plot 'samples.csv' using (strcol(2) eq 'balance' ? $6 : 1/0):36 with points pt 7 ps 0.4 title 'balance', 'samples.csv' using (strcol(2) eq 'track' ? $6 : 1/0):36 with points pt 7 ps 0.4 title 'track', 'samples.csv' using (strcol(2) eq 'disturbed' ? $6 : 1/0):36 with points pt 7 ps 0.4 title 'disturbed'
set xlabel 'I_A'
plot 'samples.csv' using (strcol(2) eq 'balance' ? $7 : 1/0):36 with points pt 7 ps 0.4 title 'balance', 'samples.csv' using (strcol(2) eq 'track' ? $7 : 1/0):36 with points pt 7 ps 0.4 title 'track', 'samples.csv' using (strcol(2) eq 'disturbed' ? $7 : 1/0):36 with points pt 7 ps 0.4 title 'disturbed'
set xlabel 'I_C'
plot 'samples.csv' using (strcol(2) eq 'balance' ? $8 : 1/0):36 with points pt 7 ps 0.4 title 'balance', 'samples.csv' using (strcol(2) eq 'track' ? $8 : 1/0):36 with points pt 7 ps 0.4 title 'track', 'samples.csv' using (strcol(2) eq 'disturbed' ? $8 : 1/0):36 with points pt 7 ps 0.4 title 'disturbed'
set xlabel 'K'
plot 'samples.csv' using (strcol(2) eq 'balance' ? $9 : 1/0):36 with points pt 7 ps 0.4 title 'balance', 'samples.csv' using (strcol(2) eq 'track' ? $9 : 1/0):36 with points pt 7 ps 0.4 title 'track', 'samples.csv' using (strcol(2) eq 'disturbed' ? $9 : 1/0):36 with points pt 7 ps 0.4 title 'disturbed'
set xlabel 'm_w'
plot 'samples.csv' using (strcol(2) eq 'balance' ? $10 : 1/0):36 with points pt 7 ps 0.4 title 'balance', 'samples.csv' using (strcol(2) eq 'track' ? $10 : 1/0):36 with points pt 7 ps 0.4 title 'track', 'samples.csv' using (strcol(2) eq 'disturbed' ? $10 : 1/0):36 with points pt 7 ps 0.4 title 'disturbed'
set xlabel 'sensors.bias.alpha'
plot 'samples.csv' using (strcol(2) eq 'balance' ? $11 : 1/0):36 with points pt 7 ps 0.4 title 'balance', 'samples.csv' using (strcol(2) eq 'track' ? $11 : 1/0):36 with points pt 7 ps 0.4 title 'track', 'samples.csv' using (strcol(2) eq 'disturbed' ? $11 : 1/0):36 with points pt 7 ps 0.4 title 'disturbed'
set xlabel 'actuator.time_constant'
plot 'samples.csv' using (strcol(2) eq 'balance' ? $12 : 1/0):36 with points pt 7 ps 0.4 title 'balance', 'samples.csv' using (strcol(2) eq 'track' ? $12 : 1/0):36 with points pt 7 ps 0.4 title 'track', 'samples.csv' using (strcol(2) eq 'disturbed' ? $12 : 1/0):36 with points pt 7 ps 0.4 title 'disturbed'
unset multiplot
set key default
set key top right
set xtics norotate
set format x '% h'
unset yrange
set output twbmr_figures.'torques_balance.png'
set multiplot layout 2,1 title 'balance: nominal run''s torques in steady state, asked and received at the wheels'
set xrange [3.8:4]
set xlabel 't (s)'
set ylabel 'torque (N m)'
plot 'torques_balance.csv' using 1:2 with lines lw 1 title 'u1', '' using 1:3 with lines lw 1 title 'T_L asked', '' using 1:4 with lines lw 1 title 'T_R asked', '' using 1:5 with lines lw 1 title 'u2', '' using 1:6 with lines lw 1 dt 2 title 'T_L received', '' using 1:7 with lines lw 1 dt 2 title 'T_R received'
set xrange [*:*]
set logscale y
set xlabel 'frequency (Hz)'
set ylabel 'amplitude of u1 (N m)'
plot 'spectrum_balance.csv' using 1:($1 > 0 ? $2 : 1/0) with lines lw 1 title 'u1, second half of the run'
unset logscale y
set xlabel 't (s)'
unset multiplot
set output twbmr_figures.'torques_track.png'
set multiplot layout 2,1 title 'track: nominal run''s torques in steady state, asked and received at the wheels'
set xrange [4.8:5]
set xlabel 't (s)'
set ylabel 'torque (N m)'
plot 'torques_track.csv' using 1:2 with lines lw 1 title 'u1', '' using 1:3 with lines lw 1 title 'T_L asked', '' using 1:4 with lines lw 1 title 'T_R asked', '' using 1:5 with lines lw 1 title 'u2', '' using 1:6 with lines lw 1 dt 2 title 'T_L received', '' using 1:7 with lines lw 1 dt 2 title 'T_R received'
set xrange [*:*]
set logscale y
set xlabel 'frequency (Hz)'
set ylabel 'amplitude of u1 (N m)'
plot 'spectrum_track.csv' using 1:($1 > 0 ? $2 : 1/0) with lines lw 1 title 'u1, second half of the run'
unset logscale y
set xlabel 't (s)'
unset multiplot
set output twbmr_figures.'torques_disturbed.png'
set multiplot layout 2,1 title 'disturbed: nominal run''s torques in steady state, asked and received at the wheels'
set xrange [3.8:4]
set xlabel 't (s)'
set ylabel 'torque (N m)'
plot 'torques_disturbed.csv' using 1:2 with lines lw 1 title 'u1', '' using 1:3 with lines lw 1 title 'T_L asked', '' using 1:4 with lines lw 1 title 'T_R asked', '' using 1:5 with lines lw 1 title 'u2', '' using 1:6 with lines lw 1 dt 2 title 'T_L received', '' using 1:7 with lines lw 1 dt 2 title 'T_R received'
set xrange [*:*]
set logscale y
set xlabel 'frequency (Hz)'
set ylabel 'amplitude of u1 (N m)'
plot 'spectrum_disturbed.csv' using 1:($1 > 0 ? $2 : 1/0) with lines lw 1 title 'u1, second half of the run'
unset logscale y
set xlabel 't (s)'
unset multiplot
