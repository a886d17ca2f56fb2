import sys, pitch
x, rate = pitch.read(sys.argv[1]); t = pitch.track(x, rate)
lo, hi = float(sys.argv[2]), float(sys.argv[3])
print(' '.join('%.2f:%.0f' % (tm, f) for tm, f in t if lo <= tm <= hi))
