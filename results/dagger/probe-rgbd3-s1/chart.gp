# gnuplot script of the benchmark chart; redraw with: gnuplot results/dagger/probe-rgbd3-s1/chart.gp
set terminal pngcairo size 1400,900 font 'sans,11' noenhanced
set output "results/dagger/probe-rgbd3-s1/chart.png"
$SUCC << EOD
"Straight easy" 30.000 10.779 60.322 20.000 5.668 50.984
"Straight medium" 40.000 16.818 68.733 70.000 39.678 89.221
"Straight hard" 30.000 10.779 60.322 10.000 1.788 40.415
"Straight avg" 33.333 19.230 51.220 33.333 19.230 51.220
"Curved easy" 10.000 1.788 40.415 10.000 1.788 40.415
"Curved medium" 30.000 10.779 60.322 30.000 10.779 60.322
"Curved hard" 20.000 5.668 50.984 20.000 5.668 50.984
"Curved avg" 20.000 9.505 37.306 20.000 9.505 37.306
"All" 26.667 17.133 39.009 26.667 17.133 39.009
EOD
$SPL << EOD
"Straight easy" 30.000 0.000 60.000 10.934 0.000 30.934
"Straight medium" 39.976 10.000 69.976 61.262 31.292 89.945
"Straight hard" 20.260 4.108 42.892 5.360 0.000 16.081
"Straight avg" 30.079 14.703 46.745 25.852 12.098 40.721
"Curved easy" 4.052 0.000 12.157 4.245 0.000 12.734
"Curved medium" 9.327 0.000 22.191 14.971 0.000 37.331
"Curved hard" 7.295 0.000 16.731 6.718 0.000 18.358
"Curved avg" 6.892 1.956 13.482 8.645 2.014 16.664
"All" 18.485 10.014 27.425 17.248 9.278 26.748
EOD
set multiplot layout 2,1 title "probe-rgbd3-s1: 10 episodes per category, bars = 95 % intervals"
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
plot $SUCC using 2:3:4 title "rgbd3-s1", \
     $SUCC using 5:6:7 title "feudal_depth_twin"
unset key
set ylabel "SPL (%)"
plot $SPL using 2:3:4 title "rgbd3-s1", \
     $SPL using 5:6:7 title "feudal_depth_twin"
unset multiplot
