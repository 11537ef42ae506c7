# SPL against the start geodesic d0. Run: gnuplot -e "term='svg'; out='spl_d0.svg'" spl_d0.gp
if (!exists('term')) term = 'pngcairo'
if (!exists('out')) out = 'spl_d0.png'
eval "set terminal ".term
set output out
set title 'SPL against the start geodesic distance d0'
set xlabel 'd0 (m)'
set ylabel 'SPL'
set yrange [-0.02:1.02]
set grid
set key top right noenhanced
plot 'spl_d0.dat' index 0 using 1:2 with points pt 7 ps 0.5 lc rgb '#3c78b4' notitle, \
     'spl_d0_bins.dat' index 0 using 1:2 with linespoints lw 2 pt 5 lc rgb '#3c78b4' title "eam-mhr (2 m bins)", \
     'spl_d0.dat' index 1 using 1:2 with points pt 7 ps 0.5 lc rgb '#e69632' notitle, \
     'spl_d0_bins.dat' index 1 using 1:2 with linespoints lw 2 pt 5 lc rgb '#e69632' title "esc (2 m bins)", \
     'spl_d0.dat' index 2 using 1:2 with points pt 7 ps 0.5 lc rgb '#50a050' notitle, \
     'spl_d0_bins.dat' index 2 using 1:2 with linespoints lw 2 pt 5 lc rgb '#50a050' title "frontier (2 m bins)", \
     'spl_d0.dat' index 3 using 1:2 with points pt 7 ps 0.5 lc rgb '#c83c3c' notitle, \
     'spl_d0_bins.dat' index 3 using 1:2 with linespoints lw 2 pt 5 lc rgb '#c83c3c' title "eam-sbert-base (2 m bins)", \
     'spl_d0.dat' index 4 using 1:2 with points pt 7 ps 0.5 lc rgb '#8c64b4' notitle, \
     'spl_d0_bins.dat' index 4 using 1:2 with linespoints lw 2 pt 5 lc rgb '#8c64b4' title "llm-eam (2 m bins)", \
     'spl_d0.dat' index 5 using 1:2 with points pt 7 ps 0.5 lc rgb '#8c5a46' notitle, \
     'spl_d0_bins.dat' index 5 using 1:2 with linespoints lw 2 pt 5 lc rgb '#8c5a46' title "glip-eam (2 m bins)", \
     'spl_d0.dat' index 6 using 1:2 with points pt 7 ps 0.5 lc rgb '#d278be' notitle, \
     'spl_d0_bins.dat' index 6 using 1:2 with linespoints lw 2 pt 5 lc rgb '#d278be' title "mhr-random (2 m bins)", \
     'spl_d0.dat' index 7 using 1:2 with points pt 7 ps 0.5 lc rgb '#7f7f7f' notitle, \
     'spl_d0_bins.dat' index 7 using 1:2 with linespoints lw 2 pt 5 lc rgb '#7f7f7f' title "mhr-llm (2 m bins)", \
     'spl_d0.dat' index 8 using 1:2 with points pt 7 ps 0.5 lc rgb '#3c78b4' notitle, \
     'spl_d0_bins.dat' index 8 using 1:2 with linespoints lw 2 pt 5 lc rgb '#3c78b4' title "no-diffusion (2 m bins)", \
     'spl_d0.dat' index 9 using 1:2 with points pt 7 ps 0.5 lc rgb '#e69632' notitle, \
     'spl_d0_bins.dat' index 9 using 1:2 with linespoints lw 2 pt 5 lc rgb '#e69632' title "no-propagation (2 m bins)", \
     'spl_d0.dat' index 10 using 1:2 with points pt 7 ps 0.5 lc rgb '#50a050' notitle, \
     'spl_d0_bins.dat' index 10 using 1:2 with linespoints lw 2 pt 5 lc rgb '#50a050' title "no-tsp (2 m bins)", \
     'spl_d0.dat' index 11 using 1:2 with points pt 7 ps 0.5 lc rgb '#c83c3c' notitle, \
     'spl_d0_bins.dat' index 11 using 1:2 with linespoints lw 2 pt 5 lc rgb '#c83c3c' title "oracle-rooms (2 m bins)", \
     'spl_d0.dat' index 12 using 1:2 with points pt 7 ps 0.5 lc rgb '#8c64b4' notitle, \
     'spl_d0_bins.dat' index 12 using 1:2 with linespoints lw 2 pt 5 lc rgb '#8c64b4' title "oracle-seen-rooms (2 m bins)", \
     'spl_d0.dat' index 13 using 1:2 with points pt 7 ps 0.5 lc rgb '#8c5a46' notitle, \
     'spl_d0_bins.dat' index 13 using 1:2 with linespoints lw 2 pt 5 lc rgb '#8c5a46' title "frontier-oracle-detector (2 m bins)", \
     'spl_d0.dat' index 14 using 1:2 with points pt 7 ps 0.5 lc rgb '#d278be' notitle, \
     'spl_d0_bins.dat' index 14 using 1:2 with linespoints lw 2 pt 5 lc rgb '#d278be' title "eam-mhr-oracle-detector (2 m bins)"
