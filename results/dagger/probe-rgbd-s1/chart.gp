# gnuplot script of the benchmark chart; redraw with: gnuplot results/dagger/probe-rgbd-s1/chart.gp
set terminal pngcairo size 1400,900 font 'sans,11' noenhanced
set output "results/dagger/probe-rgbd-s1/chart.png"
$SUCC << EOD
"Straight easy" 30.000 10.779 60.322 20.000 5.668 50.984
"Straight medium" 50.000 23.659 76.341 70.000 39.678 89.221
"Straight hard" 50.000 23.659 76.341 10.000 1.788 40.415
"Straight avg" 43.333 27.377 60.803 33.333 19.230 51.220
"Curved easy" 10.000 1.788 40.415 10.000 1.788 40.415
"Curved medium" 40.000 16.818 68.733 30.000 10.779 60.322
"Curved hard" 0.000 0.000 27.753 20.000 5.668 50.984
"Curved avg" 16.667 7.337 33.564 20.000 9.505 37.306
"All" 30.000 19.898 42.509 26.667 17.133 39.009
EOD
$SPL << EOD
"Straight easy" 30.000 0.000 60.000 10.934 0.000 30.934
"Straight medium" 41.573 13.170 71.573 61.262 31.292 89.945
"Straight hard" 27.191 7.966 50.333 5.360 0.000 16.081
"Straight avg" 32.921 18.506 49.143 25.852 12.098 40.721
"Curved easy" 0.843 0.000 2.529 4.245 0.000 12.734
"Curved medium" 32.806 8.939 61.418 14.971 0.000 37.331
"Curved hard" 0.000 0.000 0.000 6.718 0.000 18.358
"Curved avg" 11.216 1.984 22.451 8.645 2.014 16.664
"All" 22.069 12.653 31.411 17.248 9.278 26.748
EOD
set multiplot layout 2,1 title "probe-rgbd-s1: 10 episodes per category, bars = 95 % intervals"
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
plot $SUCC using 2:3:4 title "rgbd-s1", \
     $SUCC using 5:6:7 title "feudal_depth_twin"
unset key
set ylabel "SPL (%)"
plot $SPL using 2:3:4 title "rgbd-s1", \
     $SPL using 5:6:7 title "feudal_depth_twin"
unset multiplot
