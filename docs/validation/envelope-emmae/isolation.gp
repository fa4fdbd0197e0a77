set terminal pngcairo size 1200,480
set output 'isolation.png'
set termoption noenhanced
set title 'Correct isolation rate (n/a: not drawn)'
set ylabel 'isolated correctly [%]'
set style data histograms
set style histogram clustered gap 1
set style fill solid 0.8 border -1
set boxwidth 0.9
set grid ytics
set key outside right top
set xtics rotate by -30
set yrange [0:*]
set datafile missing 'NaN'
plot for [i=2:2] 'isolation.dat' using i:xtic(1) title columnheader(i)
