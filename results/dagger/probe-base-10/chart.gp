# gnuplot script of the benchmark chart; redraw with: gnuplot results/probe-base-10/chart.gp
set terminal pngcairo size 1400,900 font 'sans,11' noenhanced
set output "results/probe-base-10/chart.png"
$SUCC << EOD
"Straight easy" 40.000 16.818 68.733 40.000 16.818 68.733 20.000 5.668 50.984
"Straight medium" 60.000 31.267 83.182 50.000 23.659 76.341 70.000 39.678 89.221
"Straight hard" 20.000 5.668 50.984 50.000 23.659 76.341 10.000 1.788 40.415
"Straight avg" 40.000 24.591 57.680 46.667 30.232 63.858 33.333 19.230 51.220
"Curved easy" 10.000 1.788 40.415 20.000 5.668 50.984 10.000 1.788 40.415
"Curved medium" 30.000 10.779 60.322 20.000 5.668 50.984 30.000 10.779 60.322
"Curved hard" 30.000 10.779 60.322 20.000 5.668 50.984 20.000 5.668 50.984
"Curved avg" 23.333 11.792 40.928 20.000 9.505 37.306 20.000 9.505 37.306
"All" 31.667 21.306 44.234 33.333 22.729 45.943 26.667 17.133 39.009
EOD
$SPL << EOD
"Straight easy" 21.734 0.889 50.845 39.912 10.000 69.912 10.934 0.000 30.934
"Straight medium" 43.273 15.156 71.703 34.858 10.376 63.434 61.262 31.292 89.945
"Straight hard" 11.480 0.000 29.883 30.182 9.219 54.055 5.360 0.000 16.081
"Straight avg" 25.496 12.130 40.774 34.984 19.820 50.515 25.852 12.098 40.721
"Curved easy" 8.724 0.000 26.173 16.344 0.000 40.342 4.245 0.000 12.734
"Curved medium" 24.898 0.000 50.834 18.509 0.000 45.567 14.971 0.000 37.331
"Curved hard" 17.022 0.000 37.427 17.079 0.000 42.381 6.718 0.000 18.358
"Curved avg" 16.882 6.477 29.888 17.310 5.802 29.765 8.645 2.014 16.664
"All" 21.189 12.244 30.775 26.147 16.391 36.371 17.248 9.278 26.748
EOD
set multiplot layout 2,1 title "probe-base: 10 episodes per category, bars = 95 % intervals"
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
plot $SUCC using 2:3:4 title "bundled", \
     $SUCC using 5:6:7 title "s1", \
     $SUCC using 8:9:10 title "twin"
unset key
set ylabel "SPL (%)"
plot $SPL using 2:3:4 title "bundled", \
     $SPL using 5:6:7 title "s1", \
     $SPL using 8:9:10 title "twin"
unset multiplot
