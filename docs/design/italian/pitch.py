# Port of tests/speech/pitch_tracker.cpp (10 ms hop, 40 ms window, 60..400 Hz, r > 0.6,
# rms > 150, zero crossings < window/8, submultiple check, parabolic interpolation).
import sys, wave, struct, math
def read(path):
    w = wave.open(path); n = w.getnframes(); rate = w.getframerate()
    x = struct.unpack('<%dh' % n, w.readframes(n)); return list(x), rate
def track(x, rate):
    hop, win = rate // 100, rate * 40 // 1000
    minlag, maxlag = rate // 400, rate // 60
    out = []; c = win // 2
    while c + win // 2 + maxlag < len(x):
        b = c - win // 2; seg = x[b:b + win]
        energy = sum(v * v for v in seg); rms = math.sqrt(energy / win)
        cross = sum(1 for n in range(1, win) if (seg[n] >= 0) != (seg[n - 1] >= 0))
        f0 = 0.0
        if rms > 150 and cross < win // 8:
            r = [0.0] * (maxlag + 2)
            for lag in range(minlag, maxlag + 2):
                y = x[b + lag:b + lag + win]
                xy = sum(a * z for a, z in zip(seg, y)); yy = sum(z * z for z in y)
                r[lag] = xy / math.sqrt(energy * yy + 1e-9)
            best = max(range(minlag, maxlag + 1), key=lambda l: (r[l], -l))
            if r[best] > 0.6:
                lag = best
                for k in (4, 3, 2):
                    l = int(round(best / k))
                    if l <= minlag: continue
                    peak = l
                    for d in range(-2, 3):
                        if minlag < l + d < maxlag and r[l + d] > r[peak]: peak = l + d
                    if r[peak] >= 0.95 * r[best]: lag = peak; break
                a, m, z = r[lag - 1], r[lag], r[lag + 1]; den = a - 2 * m + z
                shift = 0.5 * (a - z) / den if abs(den) > 1e-12 else 0
                f0 = rate / (lag + shift)
        out.append((c / rate, f0)); c += hop
    return out
def median(v):
    v = sorted(v); n = len(v)
    return 0 if not n else (v[n // 2] if n % 2 else 0.5 * (v[n // 2 - 1] + v[n // 2]))
if __name__ == '__main__':
    x, rate = read(sys.argv[1]); t = track(x, rate)
    voiced = [(tm, f) for tm, f in t if f > 0]
    fs = [f for _, f in voiced]
    print('%s: %d voiced frames, median %.0f Hz, min %.0f max %.0f, 10-90%% %.0f..%.0f' % (sys.argv[1], len(fs), median(fs), min(fs), max(fs), sorted(fs)[len(fs)//10], sorted(fs)[len(fs)*9//10]))
    # first and last voiced 250 ms
    if voiced:
        t0, t1 = voiced[0][0], voiced[-1][0]
        thirds = [median([f for tm, f in voiced if t0 + k * (t1 - t0) / 3 <= tm <= t0 + (k + 1) * (t1 - t0) / 3]) for k in range(3)]
        last = median([f for tm, f in voiced if tm >= t1 - 0.15])
        print('  thirds median: %.0f %.0f %.0f ; last 150 ms median %.0f; last voiced frames: %s' % (thirds[0], thirds[1], thirds[2], last, ' '.join('%.0f' % f for _, f in voiced[-6:])))
