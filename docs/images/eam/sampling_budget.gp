# gnuplot sampling_budget.gp (from docs/images/eam): EPP at 40% observed and
# the mean of the four shares against seconds a call.
set terminal pngcairo size 900,520 font "sans,11"
set output "sampling_budget.png"
set logscale x
set xlabel "seconds an inpainter call (one torch thread)"
set ylabel "EPP %"
set key bottom right
set grid
set yrange [0:75]
set title "The EAM's inpainter: one step (each cell's marginal) against committed DDIM samples"
one(s, v) = (s == 1 ? v : 1/0)
many(s, v) = (s > 1 ? v : 1/0)
plot "sampling_budget.dat" using 3:(one($1, $5)) with linespoints pt 7 lw 2 title "1 step: EPP at 40% (1, 2, 4, 8, 16 samples)", \
     "" using 3:(many($1, $5)):(sprintf("%dx%d", $1, $2)) with labels point pt 5 offset 0,1 title "2-5 steps x samples: EPP at 40%", \
     "" using 3:(one($1, $8)) with linespoints pt 6 lw 2 dt 2 title "1 step: mean of the 4 shares", \
     "" using 3:(many($1, $8)) with points pt 4 title "2-5 steps: mean of the 4 shares"
