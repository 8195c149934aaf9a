set terminal pngcairo size 900,560 enhanced font 'DejaVu Sans,11'
set output 'clustered_vehicles.png'
set title 'Four methods on 4 clustered targets with 3, 5 and 7 vehicles (ch. 4, Fig. comp10)'
set grid
set key top right
set xlabel 'vehicles'
set ylabel 'rounds to stop (mean ± sd)'
set y2label 'seconds to stop'
set ytics nomirror
set y2tics
plot 'clustered_vehicles_0.dat' using 1:2:3 with yerrorlines lw 2 title 'grid Lévy (rounds)', 'clustered_vehicles_0.dat' using 1:4 axes x1y2 with linespoints dt 2 title 'grid Lévy (seconds)', 'clustered_vehicles_1.dat' using 1:2:3 with yerrorlines lw 2 title 'Lévy (rounds)', 'clustered_vehicles_1.dat' using 1:4 axes x1y2 with linespoints dt 2 title 'Lévy (seconds)', 'clustered_vehicles_2.dat' using 1:2:3 with yerrorlines lw 2 title 'grid normal (rounds)', 'clustered_vehicles_2.dat' using 1:4 axes x1y2 with linespoints dt 2 title 'grid normal (seconds)', 'clustered_vehicles_3.dat' using 1:2:3 with yerrorlines lw 2 title 'neighbouring (rounds)', 'clustered_vehicles_3.dat' using 1:4 axes x1y2 with linespoints dt 2 title 'neighbouring (seconds)'
