# gnuplot script of the benchmark chart; redraw with: gnuplot results/probe-dagger-rgbd-mpm-r3/chart.gp
set terminal pngcairo size 1400,900 font 'sans,11' noenhanced
set output "results/probe-dagger-rgbd-mpm-r3/chart.png"
$SUCC << EOD
"Straight easy" 10.000 1.788 40.415
"Straight medium" 30.000 10.779 60.322
"Straight hard" 20.000 5.668 50.984
"Straight avg" 20.000 9.505 37.306
"Curved easy" 20.000 5.668 50.984
"Curved medium" 30.000 10.779 60.322
"Curved hard" 10.000 1.788 40.415
"Curved avg" 20.000 9.505 37.306
"All" 20.000 11.829 31.782
EOD
$SPL << EOD
"Straight easy" 10.000 0.000 30.000
"Straight medium" 29.976 9.976 59.952
"Straight hard" 13.053 0.000 33.053
"Straight avg" 17.676 5.369 32.027
"Curved easy" 6.137 0.000 17.443
"Curved medium" 13.205 0.000 31.577
"Curved hard" 2.697 0.000 8.090
"Curved avg" 7.346 1.332 15.438
"All" 12.511 5.662 20.361
EOD
set multiplot layout 2,1 title "probe-dagger-rgbd-mpm-r3: 10 episodes per category, bars = 95 % intervals"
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
plot $SUCC using 2:3:4 title "dagger"
unset key
set ylabel "SPL (%)"
plot $SPL using 2:3:4 title "dagger"
unset multiplot
