# SR, SPL and SoftSPL against house_rooms with 95% bootstrap bands over houses. Run: gnuplot -e "term='svg'; out='sweep_house_rooms.svg'" sweep_house_rooms.gp
if (!exists('term')) term = 'pngcairo'
if (!exists('out')) out = 'sweep_house_rooms.png'
eval "set terminal ".term
set output out
set multiplot layout 1,3 title "SR, SPL and SoftSPL against house_rooms (95% bands over houses)" noenhanced
set grid
set key top right noenhanced
set xlabel "house_rooms" noenhanced
set yrange [0:102]
set offsets graph 0.04, graph 0.04, 0, 0
set style fill transparent solid 0.15 noborder
set xrange [-0.3:3.3]
set ylabel 'SR %'
plot 'sweep_house_rooms.dat' index 0 using 1:4:5 with filledcurves lc rgb '#3c78b4' notitle, \
     '' index 0 using 1:3:xtic(2) with linespoints lw 2 pt 7 lc rgb '#3c78b4' title "frontier", \
     'sweep_house_rooms.dat' index 1 using 1:4:5 with filledcurves lc rgb '#e69632' notitle, \
     '' index 1 using 1:3:xtic(2) with linespoints lw 2 pt 7 lc rgb '#e69632' title "esc", \
     'sweep_house_rooms.dat' index 2 using 1:4:5 with filledcurves lc rgb '#50a050' notitle, \
     '' index 2 using 1:3:xtic(2) with linespoints lw 2 pt 7 lc rgb '#50a050' title "eam-mhr"
set ylabel 'SPL %'
plot 'sweep_house_rooms.dat' index 0 using 1:7:8 with filledcurves lc rgb '#3c78b4' notitle, \
     '' index 0 using 1:6:xtic(2) with linespoints lw 2 pt 7 lc rgb '#3c78b4' title "frontier", \
     'sweep_house_rooms.dat' index 1 using 1:7:8 with filledcurves lc rgb '#e69632' notitle, \
     '' index 1 using 1:6:xtic(2) with linespoints lw 2 pt 7 lc rgb '#e69632' title "esc", \
     'sweep_house_rooms.dat' index 2 using 1:7:8 with filledcurves lc rgb '#50a050' notitle, \
     '' index 2 using 1:6:xtic(2) with linespoints lw 2 pt 7 lc rgb '#50a050' title "eam-mhr"
set ylabel 'SoftSPL %'
plot 'sweep_house_rooms.dat' index 0 using 1:10:11 with filledcurves lc rgb '#3c78b4' notitle, \
     '' index 0 using 1:9:xtic(2) with linespoints lw 2 pt 7 lc rgb '#3c78b4' title "frontier", \
     'sweep_house_rooms.dat' index 1 using 1:10:11 with filledcurves lc rgb '#e69632' notitle, \
     '' index 1 using 1:9:xtic(2) with linespoints lw 2 pt 7 lc rgb '#e69632' title "esc", \
     'sweep_house_rooms.dat' index 2 using 1:10:11 with filledcurves lc rgb '#50a050' notitle, \
     '' index 2 using 1:9:xtic(2) with linespoints lw 2 pt 7 lc rgb '#50a050' title "eam-mhr"
unset multiplot
