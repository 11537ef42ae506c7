# SR and SPL per configuration with 95% bootstrap intervals. Run: gnuplot -e "term='svg'; out='sr_spl.svg'" sr_spl.gp
if (!exists('term')) term = 'pngcairo'
if (!exists('out')) out = 'sr_spl.png'
eval "set terminal ".term
set output out
set title 'Success and SPL per configuration (95% bootstrap intervals)'
set ylabel 'percent'
set yrange [0:100]
set grid ytics
set style data histogram
set style histogram errorbars gap 2 lw 1.5
set style fill solid 0.75 border -1
set boxwidth 0.9
set key top right
set xtics noenhanced
plot 'sr_spl.dat' using 2:3:4:xtic(1) title 'SR' lc rgb '#3c78b4', \
     '' using 5:6:7 title 'SPL' lc rgb '#e69632'
