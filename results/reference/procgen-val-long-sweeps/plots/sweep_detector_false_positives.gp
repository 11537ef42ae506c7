# SR, SPL and SoftSPL against detector_false_positives with 95% bootstrap bands over houses. Run: gnuplot -e "term='svg'; out='sweep_detector_false_positives.svg'" sweep_detector_false_positives.gp
if (!exists('term')) term = 'pngcairo'
if (!exists('out')) out = 'sweep_detector_false_positives.png'
eval "set terminal ".term
set output out
set multiplot layout 1,3 title "SR, SPL and SoftSPL against detector_false_positives (95% bands over houses)" noenhanced
set grid
set key top right noenhanced
set xlabel "detector_false_positives" noenhanced
set yrange [0:102]
set offsets graph 0.04, graph 0.04, 0, 0
set style fill transparent solid 0.15 noborder
set ylabel 'SR %'
plot 'sweep_detector_false_positives.dat' index 0 using 1:4:5 with filledcurves lc rgb '#3c78b4' notitle, \
     '' index 0 using 1:3 with linespoints lw 2 pt 7 lc rgb '#3c78b4' title "frontier", \
     'sweep_detector_false_positives.dat' index 1 using 1:4:5 with filledcurves lc rgb '#e69632' notitle, \
     '' index 1 using 1:3 with linespoints lw 2 pt 7 lc rgb '#e69632' title "esc", \
     'sweep_detector_false_positives.dat' index 2 using 1:4:5 with filledcurves lc rgb '#50a050' notitle, \
     '' index 2 using 1:3 with linespoints lw 2 pt 7 lc rgb '#50a050' title "eam-mhr"
set ylabel 'SPL %'
plot 'sweep_detector_false_positives.dat' index 0 using 1:7:8 with filledcurves lc rgb '#3c78b4' notitle, \
     '' index 0 using 1:6 with linespoints lw 2 pt 7 lc rgb '#3c78b4' title "frontier", \
     'sweep_detector_false_positives.dat' index 1 using 1:7:8 with filledcurves lc rgb '#e69632' notitle, \
     '' index 1 using 1:6 with linespoints lw 2 pt 7 lc rgb '#e69632' title "esc", \
     'sweep_detector_false_positives.dat' index 2 using 1:7:8 with filledcurves lc rgb '#50a050' notitle, \
     '' index 2 using 1:6 with linespoints lw 2 pt 7 lc rgb '#50a050' title "eam-mhr"
set ylabel 'SoftSPL %'
plot 'sweep_detector_false_positives.dat' index 0 using 1:10:11 with filledcurves lc rgb '#3c78b4' notitle, \
     '' index 0 using 1:9 with linespoints lw 2 pt 7 lc rgb '#3c78b4' title "frontier", \
     'sweep_detector_false_positives.dat' index 1 using 1:10:11 with filledcurves lc rgb '#e69632' notitle, \
     '' index 1 using 1:9 with linespoints lw 2 pt 7 lc rgb '#e69632' title "esc", \
     'sweep_detector_false_positives.dat' index 2 using 1:10:11 with filledcurves lc rgb '#50a050' notitle, \
     '' index 2 using 1:9 with linespoints lw 2 pt 7 lc rgb '#50a050' title "eam-mhr"
unset multiplot
