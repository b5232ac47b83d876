# gnuplot script of the benchmark chart; redraw with: gnuplot results/probe-dagger-rgbd-mpm-r1/chart.gp
set terminal pngcairo size 1400,900 font 'sans,11' noenhanced
set output "results/probe-dagger-rgbd-mpm-r1/chart.png"
$SUCC << EOD
"Straight easy" 20.000 5.668 50.984
"Straight medium" 30.000 10.779 60.322
"Straight hard" 30.000 10.779 60.322
"Straight avg" 26.667 14.183 44.448
"Curved easy" 20.000 5.668 50.984
"Curved medium" 30.000 10.779 60.322
"Curved hard" 10.000 1.788 40.415
"Curved avg" 20.000 9.505 37.306
"All" 23.333 14.440 35.436
EOD
$SPL << EOD
"Straight easy" 20.000 0.000 50.000
"Straight medium" 12.365 0.000 32.642
"Straight hard" 19.374 0.000 42.770
"Straight avg" 17.246 5.566 30.667
"Curved easy" 1.476 0.000 3.499
"Curved medium" 16.863 0.000 40.353
"Curved hard" 1.271 0.000 3.812
"Curved avg" 6.537 0.885 14.642
"All" 11.891 5.077 19.845
EOD
set multiplot layout 2,1 title "probe-dagger-rgbd-mpm-r1: 10 episodes per category, bars = 95 % intervals"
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
