set terminal pngcairo size 900,560 enhanced font 'DejaVu Sans,11'
set output 'clustered_targets.png'
set title 'Four methods on 4, 6 and 8 clustered targets with 3 vehicles (ch. 4, Fig. comp11)'
set grid
set key top right
set xlabel 'targets'
set ylabel 'rounds to stop (mean ± sd)'
set y2label 'seconds to stop'
set ytics nomirror
set y2tics
plot 'clustered_targets_0.dat' using 1:2:3 with yerrorlines lw 2 title 'grid Lévy (rounds)', 'clustered_targets_0.dat' using 1:4 axes x1y2 with linespoints dt 2 title 'grid Lévy (seconds)', 'clustered_targets_1.dat' using 1:2:3 with yerrorlines lw 2 title 'Lévy (rounds)', 'clustered_targets_1.dat' using 1:4 axes x1y2 with linespoints dt 2 title 'Lévy (seconds)', 'clustered_targets_2.dat' using 1:2:3 with yerrorlines lw 2 title 'grid normal (rounds)', 'clustered_targets_2.dat' using 1:4 axes x1y2 with linespoints dt 2 title 'grid normal (seconds)', 'clustered_targets_3.dat' using 1:2:3 with yerrorlines lw 2 title 'neighbouring (rounds)', 'clustered_targets_3.dat' using 1:4 axes x1y2 with linespoints dt 2 title 'neighbouring (seconds)'
