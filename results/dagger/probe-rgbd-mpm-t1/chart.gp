# gnuplot script of the benchmark chart; redraw with: gnuplot results/probe-dagger-rgbd-mpm-t1/chart.gp
set terminal pngcairo size 1400,900 font 'sans,11' noenhanced
set output "results/probe-dagger-rgbd-mpm-t1/chart.png"
$SUCC << EOD
"Straight easy" 10.000 1.788 40.415
"Straight medium" 50.000 23.659 76.341
"Straight hard" 50.000 23.659 76.341
"Straight avg" 36.667 21.874 54.486
"Curved easy" 30.000 10.779 60.322
"Curved medium" 50.000 23.659 76.341
"Curved hard" 20.000 5.668 50.984
"Curved avg" 33.333 19.230 51.220
"All" 35.000 24.168 47.637
EOD
$SPL << EOD
"Straight easy" 10.000 0.000 30.000
"Straight medium" 34.283 10.000 63.541
"Straight hard" 27.735 8.675 51.330
"Straight avg" 24.006 12.074 37.623
"Curved easy" 20.082 0.000 42.893
"Curved medium" 18.237 3.735 38.492
"Curved hard" 10.049 0.000 23.062
"Curved avg" 16.123 6.901 26.508
"All" 20.064 12.145 29.045
EOD
set multiplot layout 2,1 title "probe-dagger-rgbd-mpm-t1: 10 episodes per category, bars = 95 % intervals"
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
