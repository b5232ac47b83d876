# gnuplot script of the benchmark chart; redraw with: gnuplot exp/probe-capacity-10/chart.gp
set terminal pngcairo size 1400,900 font 'sans,11' noenhanced
set output "exp/probe-capacity-10/chart.png"
$SUCC << EOD
"Straight easy" 40.000 16.818 68.733 30.000 10.779 60.322 40.000 16.818 68.733
"Straight medium" 50.000 23.659 76.341 30.000 10.779 60.322 60.000 31.267 83.182
"Straight hard" 50.000 23.659 76.341 10.000 1.788 40.415 30.000 10.779 60.322
"Straight avg" 46.667 30.232 63.858 23.333 11.792 40.928 43.333 27.377 60.803
"Curved easy" 20.000 5.668 50.984 20.000 5.668 50.984 20.000 5.668 50.984
"Curved medium" 20.000 5.668 50.984 40.000 16.818 68.733 20.000 5.668 50.984
"Curved hard" 20.000 5.668 50.984 30.000 10.779 60.322 10.000 1.788 40.415
"Curved avg" 20.000 9.505 37.306 30.000 16.665 47.876 16.667 7.337 33.564
"All" 33.333 22.729 45.943 26.667 17.133 39.009 30.000 19.898 42.509
EOD
$SPL << EOD
"Straight easy" 39.912 10.000 69.912 21.330 0.000 42.661 40.000 10.000 70.000
"Straight medium" 34.858 10.376 63.434 22.234 0.000 49.927 41.429 12.234 71.399
"Straight hard" 30.182 9.219 54.055 2.732 0.000 8.195 29.084 9.400 58.461
"Straight avg" 34.984 19.820 50.515 15.432 4.687 28.021 36.838 20.284 53.462
"Curved easy" 16.344 0.000 40.342 9.741 0.000 27.119 6.880 0.000 20.320
"Curved medium" 18.509 0.000 45.567 25.663 4.267 52.676 17.019 0.000 41.600
"Curved hard" 17.079 0.000 42.381 11.149 0.000 24.909 6.552 0.000 19.656
"Curved avg" 17.310 5.802 29.765 15.518 5.798 26.710 10.150 2.290 20.194
"All" 26.147 16.391 36.371 15.475 8.129 23.726 23.494 13.809 34.267
EOD
set multiplot layout 2,1 title "probe-capacity: 10 episodes per category, bars = 95 % intervals"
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
plot $SUCC using 2:3:4 title "s1", \
     $SUCC using 5:6:7 title "steps24k", \
     $SUCC using 8:9:10 title "w32"
unset key
set ylabel "SPL (%)"
plot $SPL using 2:3:4 title "s1", \
     $SPL using 5:6:7 title "steps24k", \
     $SPL using 8:9:10 title "w32"
unset multiplot
