#pragma once
// Zero-lag low-pass filtering of uniformly sampled data, as biomechanics filters joint angles before
// differentiating them: a 2nd-order Butterworth run forward then backward (Winter, Biomechanics and
// Motor Control of Human Movement, 4th ed., 2009, sec. 3.4.4). The two passes square the magnitude
// response, so the single pass's cutoff is raised by Winter's factor 1/0.802 to keep the -3 dB point of
// the pair at the cutoff asked for. The ends are padded by odd reflection (the signal's slope carried
// through, as SciPy's filtfilt does) and each pass starts in its steady state, so a signal that starts
// and ends at rest is not pulled at its ends.

#include <vector>

namespace ridersim::motion {

/// `samples` at `rate` [Hz] filtered with a -3 dB point at `cutoff` [Hz] (0 < cutoff < 0.5·0.802·rate).
std::vector<double> lowpassZeroLag(const std::vector<double>& samples, double rate, double cutoff);

/// The highest cutoff lowpassZeroLag accepts at `rate` [Hz]: below the Nyquist frequency after
/// Winter's correction.
double maxLowpassCutoff(double rate);

}  // namespace ridersim::motion
