# Height of the centre of mass against time, one line per run and the reference.
#   gnuplot -e "datafile='frames.csv'; outfile='com_height.png'; runs='reference a b'; comcol=9; axisname='y'; plottitle='...'" com_height.gp
# `comcol` is the frames.csv column of the "up" axis (com_x 8, com_y 9, com_z 10).
set terminal pngcairo size 1000,600 noenhanced font ",10"
set output outfile
set datafile separator ','
set title plottitle
set xlabel 't (s)'
set ylabel sprintf('centre of mass %s (m)', axisname)
set key outside right top
set grid
plot for [i=1:words(runs)] datafile skip 1 \
     using 5:(strcol(1) eq word(runs, i) ? column(comcol) : NaN) \
     with lines lw 2 dashtype i title word(runs, i)
