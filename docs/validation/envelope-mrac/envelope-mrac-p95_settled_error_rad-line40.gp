set terminal pngcairo size 640,260 font 'sans,9'
set output 'envelope-mrac-p95_settled_error_rad-line40.png'
set termoption noenhanced
set title 'mrac: p95_settled_error_rad (all), limit 0.000873'
set palette defined (0 '#d9534f', 0.5 '#bbbbbb', 1 '#5cb85c')
set cbrange [0:1]
unset colorbox
set xrange [-0.5:3.5]
set yrange [-0.5:1.5]
set xlabel 'airspeed_mps'
set xtics ('24..36' 0, '36..48' 1, '48..60' 2, '60..70' 3)
set ylabel 'turbulence'
set ytics ('none' 0, 'light' 1)
plot 'envelope-mrac-p95_settled_error_rad-line40.dat' using 1:2:(0.5):(0.5):3 with boxxyerror fs solid 0.9 lc palette notitle, '' using 1:2:4 with labels notitle
