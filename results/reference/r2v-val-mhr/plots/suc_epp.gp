# SUC and EPP per configuration with a room map. Run: gnuplot -e "term='svg'; out='suc_epp.svg'" suc_epp.gp
if (!exists('term')) term = 'pngcairo'
if (!exists('out')) out = 'suc_epp.png'
eval "set terminal ".term
set output out
set title 'Room maps: SUC and EPP per configuration (episode ends)'
set ylabel 'percent'
set yrange [0:100]
set grid ytics
set style data histogram
set style histogram clustered gap 2
set style fill solid 0.75 border -1
set boxwidth 0.9
set key top right
set xtics noenhanced rotate by -30
plot 'suc_epp.dat' using 2:xtic(1) title 'SUC' lc rgb '#50a050', \
     '' using 3 title 'EPP' lc rgb '#8c64b4'
