set terminal pngcairo size 530,320 font 'sans,9'
set output 'envelope-emmae-max_alarm_share.png'
set termoption noenhanced
set title 'emmae: max_alarm_share (all), limit 0.01'
set palette defined (0 '#d9534f', 0.5 '#bbbbbb', 1 '#5cb85c')
set cbrange [0:1]
unset colorbox
set xrange [-0.5:2.5]
set yrange [-0.5:2.5]
set xlabel 'airspeed_mps'
set xtics ('34..37' 0, '37..40' 1, '40..43' 2)
set ylabel 'turbulence'
set ytics ('none' 0, 'light' 1, 'moderate' 2)
plot 'envelope-emmae-max_alarm_share.dat' using 1:2:(0.5):(0.5):3 with boxxyerror fs solid 0.9 lc palette notitle, '' using 1:2:4 with labels notitle
