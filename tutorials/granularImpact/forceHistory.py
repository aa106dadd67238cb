"""The peak of a force history as granularImpact takes it, shared by plotGranularImpact.py
and benchmarks/granularImpact/run.sh so that both measure the same peak."""
import numpy as np

# The window of the running median that gives the peak: the force of each step scatters by
# as much as its mean (up and down, a pull included) as contacts with the obstacle are made
# and broken at remeshes, and a few steps carry spikes of 10^5 N over 10^-5 s, which no load
# cell would follow and which would move a running mean by hundreds of newtons. The median
# over 0.05 s (10 to 20 steps, weighted by their length; half the impact's rise of about
# 0.1 s) ignores both.
window = 0.05  # [s]


def running_median(t, f, width=window):
    # The median of f over [t - width/2, t + width/2], each sample weighted by its step.
    dt = np.gradient(t)
    out = np.empty_like(f)
    for k in range(len(t)):
        inside = np.abs(t - t[k]) <= width / 2
        values, weights = f[inside], dt[inside]
        order = np.argsort(values)
        cumulative = np.cumsum(weights[order])
        out[k] = values[order][np.searchsorted(cumulative, 0.5 * cumulative[-1])]
    return out
