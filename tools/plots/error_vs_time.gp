# Error against time, one line per run: RMS position error relative to the bounding-box
# diagonal (frames.csv column 6), log scale. Called by `ressort compare` as
#   gnuplot -e "datafile='frames.csv'; outfile='error.png'; runs='a b'; plottitle='...'" error_vs_time.gp
set terminal pngcairo size 1000,600 noenhanced font ",10"
set output outfile
set datafile separator ','
set title plottitle
set xlabel 't (s)'
set ylabel 'RMS position error / bounding-box diagonal'
set logscale y
set format y '%.0e'
set key outside right top
set grid
# Zero errors (frame 0) have no logarithm: plotted as gaps.
plot for [i=1:words(runs)] datafile skip 1 \
     using 5:((strcol(1) eq word(runs, i) && $6 > 0) ? $6 : NaN) \
     with lines lw 2 dashtype i title word(runs, i)
