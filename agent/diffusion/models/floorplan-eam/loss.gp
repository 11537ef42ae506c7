# Training loss of the floor-plan diffusion model. Run: gnuplot loss.gp
set terminal pngcairo size 800,480 font ',11'
set output 'loss.png'
set xlabel 'step'
set ylabel 'cross-entropy of the clean plan'
set logscale y
set grid
plot 'loss.dat' using 1:2 with lines lw 2 title 'training loss (mean over the log interval)'
