# Largest stable step per integrator: measured (bisection) beside predicted (linear theory),
# log scale. Called twice by `ressort stability` (fmt='png', then fmt='svg') as
#   gnuplot -e "datafile='.stability_plot.dat'; outfile='stability.png'; fmt='png'; \
#               plottitle='...'; count=9; ylo=-2; yhi=2" stability.gp
# datafile: one tab-separated row per integrator (no header): index from 0, name, dt_predicted,
# dt_measured (s, NaN where there is none), and a short reason where a number is missing (may be
# empty). stability.csv is not read directly: its quoted note column may hold commas.
# ylo, yhi: the y range in decades, chosen by the command so that the bottom decade is free for
# the reasons; count: the number of integrators.
if (fmt eq 'svg') {
  set terminal svg size 1000,600 noenhanced font ",10" background rgb 'white'
} else {
  set terminal pngcairo size 1000,600 noenhanced font ",10"
}
set output outfile
set datafile separator "\t"
set title plottitle
set ylabel 'largest stable step h (s)'
set logscale y
set yrange [10.0**ylo:10.0**yhi]
set format y '%.0e'
set xrange [-0.5:count-0.5]
set xtics rotate by -30 nomirror
set grid ytics
set key outside bottom center horizontal
# A missing number is NaN, a gap in the point series. gnuplot 5.4 crashes on a `with labels` series
# whose points are all undefined, and reading a NaN column makes a point undefined, so the label
# series test the text first and give every row a point (with empty text where there is nothing
# to say): above each pair, measured / predicted; upwards from the bottom decade, the reason a
# number is missing. The last series, a point on every row at the category itself, names the tics.
has(c) = strcol(c) ne 'NaN'
plot datafile using ($1-0.12):3 with points pt 5 ps 1.5 lc rgb '#1f77b4' \
       title 'predicted (linear theory)', \
     '' using ($1+0.12):4 with points pt 7 ps 1.5 lc rgb '#d62728' \
       title 'measured (largest stable h)', \
     '' using 1:(has(3) && has(4) ? ($3 > $4 ? $3 : $4) : 10.0**ylo) \
               :(has(3) && has(4) ? sprintf('ratio %.3f', $4/$3) : '') \
       with labels offset 0,1.2 notitle, \
     '' using 1:(10.0**(ylo + 0.08)):5:xtic(2) with labels rotate left notitle
