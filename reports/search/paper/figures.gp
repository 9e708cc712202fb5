set terminal pngcairo size 1100,800 font 'sans,11' noenhanced
set datafile separator ','
set key autotitle columnhead
set grid
set xlabel 't (s)'
if (!exists('twbmr_figures')) twbmr_figures = ''
set output twbmr_figures.'convergence_overshoot_0.60.png'
set logscale y
set xlabel 'evaluations'
set ylabel 'best stage cost (median over 3 seeds)'
set title 'overshoot_0.60: equal budgets of 18400 evaluations'
set key top right
plot 'convergence.csv' using (strcol(1) eq 'overshoot_0.60' && strcol(2) eq 'screen_sbplx_raced' ? $3 : 1/0):4 with lines lw 2 title 'screen_sbplx_raced', 'convergence.csv' using (strcol(1) eq 'overshoot_0.60' && strcol(2) eq 'crs2_sbplx' ? $3 : 1/0):4 with lines lw 2 title 'crs2_sbplx', 'convergence.csv' using (strcol(1) eq 'overshoot_0.60' && strcol(2) eq 'screen_neldermead' ? $3 : 1/0):4 with lines lw 2 title 'screen_neldermead', 'convergence.csv' using (strcol(1) eq 'overshoot_0.60' && strcol(2) eq 'ipop_cmaes' ? $3 : 1/0):4 with lines lw 2 title 'ipop_cmaes', 'convergence.csv' using (strcol(1) eq 'overshoot_0.60' && strcol(2) eq 'screen_sbplx_wide' ? $3 : 1/0):4 with lines lw 2 title 'screen_sbplx_wide', 'convergence.csv' using (strcol(1) eq 'overshoot_0.60' && strcol(2) eq 'screen_sbplx_linear' ? $3 : 1/0):4 with lines lw 2 title 'screen_sbplx_linear'
