# Total energy against time (frames.csv column 11), one line per run and the reference.
#   gnuplot -e "datafile='frames.csv'; outfile='energy.png'; runs='reference a b'; plottitle='...'" energy.gp
set terminal pngcairo size 1000,600 noenhanced font ",10"
set output outfile
set datafile separator ','
set title plottitle
set xlabel 't (s)'
set ylabel 'total energy (J)'
set key outside right top
set grid
plot for [i=1:words(runs)] datafile skip 1 \
     using 5:(strcol(1) eq word(runs, i) ? $11 : NaN) \
     with lines lw 2 dashtype i title word(runs, i)
