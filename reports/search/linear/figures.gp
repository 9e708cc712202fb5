set terminal pngcairo size 1100,800 font 'sans,11' noenhanced
set datafile separator ','
set key autotitle columnhead
set grid
set xlabel 't (s)'
set output 'convergence_paper_balancing.png'
set logscale y
set xlabel 'evaluations'
set ylabel 'best stage cost (median over 3 seeds)'
set title "paper_balancing: equal budgets of 26400 evaluations"
set key top right
plot 'convergence.csv' using (strcol(1) eq 'paper_balancing' && strcol(2) eq 'crs2_sbplx' ? $3 : 1/0):4 with lines lw 2 title 'crs2_sbplx', 'convergence.csv' using (strcol(1) eq 'paper_balancing' && strcol(2) eq 'screen_neldermead' ? $3 : 1/0):4 with lines lw 2 title 'screen_neldermead', 'convergence.csv' using (strcol(1) eq 'paper_balancing' && strcol(2) eq 'screen_sbplx_linear' ? $3 : 1/0):4 with lines lw 2 title 'screen_sbplx_linear'
