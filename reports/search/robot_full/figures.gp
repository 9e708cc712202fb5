set terminal pngcairo size 1100,800 font 'sans,11' noenhanced
set datafile separator ','
set key autotitle columnhead
set grid
set xlabel 't (s)'
if (!exists('twbmr_figures')) twbmr_figures = ''
set output twbmr_figures.'convergence_robot_robust_full.png'
set logscale y
set xlabel 'evaluations'
set ylabel 'best stage cost (median over 3 seeds)'
set title 'robot_robust_full: equal budgets of 7500 evaluations'
set key top right
plot 'convergence.csv' using (strcol(1) eq 'robot_robust_full' && strcol(2) eq 'sbplx_local' ? $3 : 1/0):4 with lines lw 2 title 'sbplx_local', 'convergence.csv' using (strcol(1) eq 'robot_robust_full' && strcol(2) eq 'screen_neldermead' ? $3 : 1/0):4 with lines lw 2 title 'screen_neldermead', 'convergence.csv' using (strcol(1) eq 'robot_robust_full' && strcol(2) eq 'crs2_sbplx' ? $3 : 1/0):4 with lines lw 2 title 'crs2_sbplx'
