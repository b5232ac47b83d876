# gnuplot script of the benchmark chart; redraw with: gnuplot results/dagger/probe-rgbd3-r3/chart.gp
set terminal pngcairo size 1400,900 font 'sans,11' noenhanced
set output "results/dagger/probe-rgbd3-r3/chart.png"
$SUCC << EOD
"Straight easy" 20.000 5.668 50.984 20.000 5.668 50.984
"Straight medium" 60.000 31.267 83.182 70.000 39.678 89.221
"Straight hard" 40.000 16.818 68.733 10.000 1.788 40.415
"Straight avg" 40.000 24.591 57.680 33.333 19.230 51.220
"Curved easy" 20.000 5.668 50.984 10.000 1.788 40.415
"Curved medium" 60.000 31.267 83.182 30.000 10.779 60.322
"Curved hard" 30.000 10.779 60.322 20.000 5.668 50.984
"Curved avg" 36.667 21.874 54.486 20.000 9.505 37.306
"All" 38.333 27.088 50.982 26.667 17.133 39.009
EOD
$SPL << EOD
"Straight easy" 20.000 0.000 50.000 10.934 0.000 30.934
"Straight medium" 43.097 15.734 71.815 61.262 31.292 89.945
"Straight hard" 18.094 2.020 40.312 5.360 0.000 16.081
"Straight avg" 27.064 13.248 43.004 25.852 12.098 40.721
"Curved easy" 12.410 0.000 29.788 4.245 0.000 12.734
"Curved medium" 20.256 6.183 38.228 14.971 0.000 37.331
"Curved hard" 14.511 0.000 29.746 6.718 0.000 18.358
"Curved avg" 15.726 7.644 25.807 8.645 2.014 16.664
"All" 21.395 13.036 30.517 17.248 9.278 26.748
EOD
set multiplot layout 2,1 title "probe-rgbd3-r3: 10 episodes per category, bars = 95 % intervals"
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
plot $SUCC using 2:3:4 title "rgbd3-r3", \
     $SUCC using 5:6:7 title "feudal_depth_twin"
unset key
set ylabel "SPL (%)"
plot $SPL using 2:3:4 title "rgbd3-r3", \
     $SPL using 5:6:7 title "feudal_depth_twin"
unset multiplot
