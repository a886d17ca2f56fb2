import sys, pitch
# measure as animconv would see the phrase: audio cut at the last non-pause segment's end
x, rate = pitch.read(sys.argv[1]); end = float(sys.argv[2]); nuc = (float(sys.argv[3]), float(sys.argv[4]))
t = pitch.track(x[:int(end * rate)], rate)
v = [(tm, f) for tm, f in t if f > 0]
nucleus = pitch.median([f for tm, f in v if nuc[0] <= tm < nuc[1]])
final = pitch.median([f for tm, f in v if tm >= v[-1][0] - 0.06])
print('%s: nucleus(%.2f-%.2f) median %.0f Hz, final 60 ms median %.0f Hz, ratio %.2f, last frames %s' % (sys.argv[1], nuc[0], nuc[1], nucleus, final, final / nucleus, ' '.join('%.2f:%.0f' % p for p in v[-4:])))
