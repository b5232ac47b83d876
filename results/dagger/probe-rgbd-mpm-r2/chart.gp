# gnuplot script of the benchmark chart; redraw with: gnuplot results/probe-dagger-rgbd-mpm-r2/chart.gp
set terminal pngcairo size 1400,900 font 'sans,11' noenhanced
set output "results/probe-dagger-rgbd-mpm-r2/chart.png"
$SUCC << EOD
"Straight easy" 40.000 16.818 68.733
"Straight medium" 30.000 10.779 60.322
"Straight hard" 0.000 0.000 27.753
"Straight avg" 23.333 11.792 40.928
"Curved easy" 10.000 1.788 40.415
"Curved medium" 0.000 0.000 27.753
"Curved hard" 10.000 1.788 40.415
"Curved avg" 6.667 1.848 21.323
"All" 15.000 8.097 26.115
EOD
$SPL << EOD
"Straight easy" 16.121 1.657 35.889
"Straight medium" 22.412 0.000 49.927
"Straight hard" 0.000 0.000 0.000
"Straight avg" 12.845 3.437 25.046
"Curved easy" 5.550 0.000 16.649
"Curved medium" 0.000 0.000 0.000
"Curved hard" 9.958 0.000 29.873
"Curved avg" 5.169 0.000 13.658
"All" 9.007 3.136 15.872
EOD
set multiplot layout 2,1 title "probe-dagger-rgbd-mpm-r2: 10 episodes per category, bars = 95 % intervals"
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
