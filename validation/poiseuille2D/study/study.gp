# gnuplot script written by sphStudy: gnuplot study.gp gives study.png
set terminal pngcairo size 960,640 font ',11' noenhanced
set output 'study.png'
set title 'sphStudy of poiseuille2D: error against wall time'
set logscale xy
set grid
set key top right box opaque
set xlabel 'wall time of sphFoam (s, 1 thread)'
set ylabel 'L2 error of u_x / U at t = 0.5 s'
set offsets graph 0.05, graph 0.05, graph 0.08, graph 0.05
plot 'study.dat' index 0 using 5:7 with linespoints lw 2 pt 7 lc 1 title 'seed (order 0.94)', '' index 0 using 5:7:(sprintf('dx %g', $2)) with labels offset char 0,0.8 tc lt 1 notitle, 'study.dat' index 1 using 5:7 with linespoints lw 2 pt 7 lc 2 title 'wendlandC2 (order 0.16)', '' index 1 using 5:7:(sprintf('dx %g', $2)) with labels offset char 0,0.8 tc lt 2 notitle
