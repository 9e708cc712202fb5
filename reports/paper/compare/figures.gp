set terminal pngcairo size 1100,800 font 'sans,11' noenhanced
set datafile separator ','
set key autotitle columnhead
set grid
set xlabel 't (s)'
if (!exists('twbmr_figures')) twbmr_figures = ''
set output twbmr_figures.'compare.png'
set datafile separator ','
unset xlabel
set multiplot layout 2,3 title 'Each controller tuned from the same seeds: one point a seed'
set key off
set xrange [0.5:2.5]
set xtics ('ftsmc' 1, 'hsmc' 2)
set title 'cost'
plot 'compare.csv' every ::1 using ((strcol(1) eq 'ftsmc' ? 1 : strcol(1) eq 'hsmc' ? 2 : NaN) + 0.02 * (column(2) - 4)):3 with points pt 7 ps 1.2
set title 'compare.settle_alpha'
plot 'compare.csv' every ::1 using ((strcol(1) eq 'ftsmc' ? 1 : strcol(1) eq 'hsmc' ? 2 : NaN) + 0.02 * (column(2) - 4)):4 with points pt 7 ps 1.2
set title 'compare.overshoot_alpha'
plot 'compare.csv' every ::1 using ((strcol(1) eq 'ftsmc' ? 1 : strcol(1) eq 'hsmc' ? 2 : NaN) + 0.02 * (column(2) - 4)):5 with points pt 7 ps 1.2
set title 'compare_dist.settle_alpha'
plot 'compare.csv' every ::1 using ((strcol(1) eq 'ftsmc' ? 1 : strcol(1) eq 'hsmc' ? 2 : NaN) + 0.02 * (column(2) - 4)):7 with points pt 7 ps 1.2
set title 'compare_dist.overshoot_alpha'
plot 'compare.csv' every ::1 using ((strcol(1) eq 'ftsmc' ? 1 : strcol(1) eq 'hsmc' ? 2 : NaN) + 0.02 * (column(2) - 4)):8 with points pt 7 ps 1.2
unset multiplot
