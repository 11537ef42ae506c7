# SUC and EPP against steps, per (classifier, diffusion). Run: gnuplot eam_curve.gp
set terminal pngcairo size 1200,480 font 'sans,11'
set output 'eam_curve.png'
set multiplot layout 1,2
set xlabel 'steps'
set key bottom right
set grid
set ylabel 'SUC (%)'
set title 'SUC while exploring'
plot 'eam_curve.dat' using 1:2 with linespoints title 'sbert + diffusion'
set ylabel 'EPP (%)'
set title 'EPP while exploring'
plot 'eam_curve.dat' using 1:3 with linespoints title 'sbert + diffusion'
unset multiplot
