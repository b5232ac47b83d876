# gnuplot script of the benchmark chart; redraw with: gnuplot results/dagger/probe-rgbd-mpm3-r1/chart.gp
set terminal pngcairo size 1400,900 font 'sans,11' noenhanced
set output "results/dagger/probe-rgbd-mpm3-r1/chart.png"
$SUCC << EOD
"Straight easy" 20.000 5.668 50.984 20.000 5.668 50.984
"Straight medium" 60.000 31.267 83.182 70.000 39.678 89.221
"Straight hard" 30.000 10.779 60.322 10.000 1.788 40.415
"Straight avg" 36.667 21.874 54.486 33.333 19.230 51.220
"Curved easy" 10.000 1.788 40.415 10.000 1.788 40.415
"Curved medium" 10.000 1.788 40.415 30.000 10.779 60.322
"Curved hard" 20.000 5.668 50.984 20.000 5.668 50.984
"Curved avg" 13.333 5.310 29.681 20.000 9.505 37.306
"All" 25.000 15.777 37.232 26.667 17.133 39.009
EOD
$SPL << EOD
"Straight easy" 13.995 0.000 35.982 10.934 0.000 30.934
"Straight medium" 51.123 21.182 81.063 61.262 31.292 89.945
"Straight hard" 14.745 0.000 32.546 5.360 0.000 16.081
"Straight avg" 26.621 12.718 41.680 25.852 12.098 40.721
"Curved easy" 8.612 0.000 25.835 4.245 0.000 12.734
"Curved medium" 4.938 0.000 14.815 14.971 0.000 37.331
"Curved hard" 11.762 0.000 29.043 6.718 0.000 18.358
"Curved avg" 8.437 1.646 16.968 8.645 2.014 16.664
"All" 17.529 9.529 26.367 17.248 9.278 26.748
EOD
set multiplot layout 2,1 title "probe-rgbd-mpm3-r1: 10 episodes per category, bars = 95 % intervals"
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
plot $SUCC using 2:3:4 title "r1", \
     $SUCC using 5:6:7 title "feudal_depth_twin"
unset key
set ylabel "SPL (%)"
plot $SPL using 2:3:4 title "r1", \
     $SPL using 5:6:7 title "feudal_depth_twin"
unset multiplot
