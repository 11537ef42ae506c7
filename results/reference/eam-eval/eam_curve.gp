# SUC and EPP against steps, per (classifier, diffusion). Run: gnuplot eam_curve.gp
set terminal pngcairo size 1200,480 font 'sans,11'
set output 'eam_curve.png'
set multiplot layout 1,2
set xlabel 'steps'
set key bottom right
set grid
set ylabel 'SUC (%)'
set title 'SUC while exploring'
plot 'eam_curve.dat' using 1:2 with linespoints title 'sbert + diffusion', 'eam_curve.dat' using 1:4 with linespoints title 'sbert', 'eam_curve.dat' using 1:6 with linespoints title 'sbert-base + diffusion', 'eam_curve.dat' using 1:8 with linespoints title 'sbert-base', 'eam_curve.dat' using 1:10 with linespoints title 'naive-bayes + diffusion', 'eam_curve.dat' using 1:12 with linespoints title 'naive-bayes', 'eam_curve.dat' using 1:14 with linespoints title 'visual + diffusion', 'eam_curve.dat' using 1:16 with linespoints title 'visual'
set ylabel 'EPP (%)'
set title 'EPP while exploring'
plot 'eam_curve.dat' using 1:3 with linespoints title 'sbert + diffusion', 'eam_curve.dat' using 1:5 with linespoints title 'sbert', 'eam_curve.dat' using 1:7 with linespoints title 'sbert-base + diffusion', 'eam_curve.dat' using 1:9 with linespoints title 'sbert-base', 'eam_curve.dat' using 1:11 with linespoints title 'naive-bayes + diffusion', 'eam_curve.dat' using 1:13 with linespoints title 'naive-bayes', 'eam_curve.dat' using 1:15 with linespoints title 'visual + diffusion', 'eam_curve.dat' using 1:17 with linespoints title 'visual'
unset multiplot
