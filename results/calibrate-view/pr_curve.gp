set terminal pngcairo size 900,420 font 'sans,10'
set output "results/calibrate-view/pr_curve.png"
set multiplot layout 1,2 title "Goal matcher: goal within 1 m and in view (474 of 5386 views)"
set grid
set key bottom left
set xlabel 'recall'
set ylabel 'precision'
set xrange [0:1]
set yrange [0:1.02]
plot "results/calibrate-view/pr_curve.tsv" using 3:2 with linespoints pt 7 ps 0.4 title 'threshold sweep', '-' using 1:2 with points pt 9 ps 2 title "beta = 0.71"
0.681435 0.752914
e
set xlabel 'threshold (beta)'
set ylabel ''
set key top right
plot "results/calibrate-view/pr_curve.tsv" using 1:2 with lines lw 2 title 'precision', '' using 1:3 with lines lw 2 title 'recall', '' using 1:4 with lines lw 2 dt 2 title 'F1'
unset multiplot
