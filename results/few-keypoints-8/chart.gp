# gnuplot script of the benchmark chart; redraw with: gnuplot results/few-keypoints-8/chart.gp
set terminal pngcairo size 1400,900 font 'sans,11' noenhanced
set output "results/few-keypoints-8/chart.png"
$SUCC << EOD
"Straight easy" 0.000 0.000 32.441 12.500 2.242 47.089
"Straight medium" 0.000 0.000 32.441 0.000 0.000 32.441
"Straight hard" 0.000 0.000 32.441 0.000 0.000 32.441
"Straight avg" 0.000 0.000 13.798 4.167 0.739 20.242
"Curved easy" 0.000 0.000 32.441 0.000 0.000 32.441
"Curved medium" 0.000 0.000 32.441 0.000 0.000 32.441
"Curved hard" 12.500 2.242 47.089 12.500 2.242 47.089
"Curved avg" 4.167 0.739 20.242 4.167 0.739 20.242
"All" 2.083 0.369 10.899 4.167 1.150 13.976
EOD
$SPL << EOD
"Straight easy" 0.000 0.000 0.000 12.500 0.000 37.500
"Straight medium" 0.000 0.000 0.000 0.000 0.000 0.000
"Straight hard" 0.000 0.000 0.000 0.000 0.000 0.000
"Straight avg" 0.000 0.000 0.000 4.167 0.000 12.500
"Curved easy" 0.000 0.000 0.000 0.000 0.000 0.000
"Curved medium" 0.000 0.000 0.000 0.000 0.000 0.000
"Curved hard" 11.852 0.000 35.557 12.174 0.000 36.521
"Curved avg" 3.951 0.000 11.852 4.058 0.000 12.174
"All" 1.975 0.000 5.926 4.112 0.000 10.308
EOD
set multiplot layout 2,1 title "few_keypoints: 8 episodes per category, bars = 95 % intervals"
set style data histograms
set style histogram errorbars gap 2 lw 1
set style fill solid 0.8 border -1
set boxwidth 0.9
set yrange [0:105]
set grid ytics
set bmargin 4
set key outside top center horizontal
set xtics nomirror ("Straight\neasy" 0, "Straight\nmedium" 1, "Straight\nhard" 2, "Straight\navg" 3, "Curved\neasy" 4, "Curved\nmedium" 5, "Curved\nhard" 6, "Curved\navg" 7, "All" 8)
set ylabel "Success (%)"
plot $SUCC using 2:3:4 title "feudalnav", \
     $SUCC using 5:6:7 title "feudalnav_sparse"
unset key
set ylabel "SPL (%)"
plot $SPL using 2:3:4 title "feudalnav", \
     $SPL using 5:6:7 title "feudalnav_sparse"
unset multiplot
