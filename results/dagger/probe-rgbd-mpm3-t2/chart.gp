# gnuplot script of the benchmark chart; redraw with: gnuplot results/dagger/probe-rgbd-mpm3-r2/chart.gp
set terminal pngcairo size 1400,900 font 'sans,11' noenhanced
set output "results/dagger/probe-rgbd-mpm3-r2/chart.png"
$SUCC << EOD
"Straight easy" 40.000 16.818 68.733 20.000 5.668 50.984
"Straight medium" 60.000 31.267 83.182 70.000 39.678 89.221
"Straight hard" 50.000 23.659 76.341 10.000 1.788 40.415
"Straight avg" 50.000 33.154 66.846 33.333 19.230 51.220
"Curved easy" 10.000 1.788 40.415 10.000 1.788 40.415
"Curved medium" 50.000 23.659 76.341 30.000 10.779 60.322
"Curved hard" 20.000 5.668 50.984 20.000 5.668 50.984
"Curved avg" 26.667 14.183 44.448 20.000 9.505 37.306
"All" 38.333 27.088 50.982 26.667 17.133 39.009
EOD
$SPL << EOD
"Straight easy" 23.691 2.428 49.818 10.934 0.000 30.934
"Straight medium" 45.574 19.976 73.610 61.262 31.292 89.945
"Straight hard" 17.589 6.033 31.550 5.360 0.000 16.081
"Straight avg" 28.951 16.406 43.671 25.852 12.098 40.721
"Curved easy" 3.656 0.000 10.969 4.245 0.000 12.734
"Curved medium" 27.666 7.442 48.639 14.971 0.000 37.331
"Curved hard" 11.321 0.000 30.444 6.718 0.000 18.358
"Curved avg" 14.214 4.939 25.223 8.645 2.014 16.664
"All" 21.583 13.543 30.892 17.248 9.278 26.748
EOD
set multiplot layout 2,1 title "probe-rgbd-mpm3-r2: 10 episodes per category, bars = 95 % intervals"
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
plot $SUCC using 2:3:4 title "r2", \
     $SUCC using 5:6:7 title "feudal_depth_twin"
unset key
set ylabel "SPL (%)"
plot $SPL using 2:3:4 title "r2", \
     $SPL using 5:6:7 title "feudal_depth_twin"
unset multiplot
