set terminal pngcairo size 900,560 enhanced font 'DejaVu Sans,11'
set output 'sensors.png'
set title 'Grid search time against the number of vehicles (ch. 3)'
set grid
set key top right
set xlabel 'vehicles'
set ylabel 'rounds to stop (mean ± sd)'
set y2label 'seconds to stop'
set ytics nomirror
set y2tics
plot 'sensors_0.dat' using 1:2:3 with yerrorlines lw 2 title 'grid search (rounds)', 'sensors_0.dat' using 1:4 axes x1y2 with linespoints dt 2 title 'grid search (seconds)'
