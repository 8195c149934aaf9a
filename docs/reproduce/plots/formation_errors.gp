set terminal pngcairo size 900,560 enhanced font 'DejaVu Sans,11'
set output 'formation_errors.png'
set title 'Largest formation error over time (trial 0)'
set grid
set key top right
set xlabel 'time (s)'
set ylabel 'max |e_{ij}| (m)'
set logscale y
plot 'formation_0.dat' using 1:2 with lines lw 2 title 'edge, 6', 'formation_1.dat' using 1:2 with lines lw 2 title 'random, 6', 'formation_2.dat' using 1:2 with lines lw 2 title 'tetrahedron, 4', 'formation_3.dat' using 1:2 with lines lw 2 title '3D, 5', 'formation_4.dat' using 1:2 with lines lw 2 title 'anonymous, 6', 'formation_5.dat' using 1:2 with lines lw 2 title 'anonymous, 5'
