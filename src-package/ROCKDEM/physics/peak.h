/* ROCKDEM: LAMMPS-free kernel for the peak of a sampled record (doc/lab-procedures.md section 1): the
   largest value and the companion values of the sample that holds it. The decks' stop rules
   and RESULT lines and the Python tools apply the same rule to the same rows of the time
   series, so a run has one answer. */

#ifndef ROCKDEM_PHYSICS_PEAK_H
#define ROCKDEM_PHYSICS_PEAK_H

#include <algorithm>
#include <cmath>
#include <vector>

namespace ROCKDEM {

// Running maximum of a record sampled at increasing steps. The first sample of the largest
// value holds the peak (numpy's argmax on the same rows), a NaN is no sample, and a sample at
// the step last taken is skipped (a run's setup sees the step the previous run ended on).
// freeze() ends the peak at an event (a Brazilian disk that split): later samples only raise
// the largest value since the event, the freezing sample included.
class RunningPeak {
 public:
  explicit RunningPeak(int ncompanions = 0) : at_(ncompanions, 0.0) {}

  // offer the value and its companions (ncompanions of them) at `step`; true if a new peak
  bool add(long long step, double value, const double *companions)
  {
    if (samples_ > 0 && step == last_step_) return false;
    if (std::isnan(value)) return false;
    last_step_ = step;
    samples_++;
    if (frozen_) {
      after_ = std::max(after_, value);
      return false;
    }
    if (samples_ > 1 && !(value > value_)) return false;
    value_ = value;
    step_ = step;
    for (size_t k = 0; k < at_.size(); k++) at_[k] = companions[k];
    return true;
  }

  // end the peak at the sample just added (its value starts the largest value since)
  void freeze(double value)
  {
    if (frozen_ || samples_ == 0) return;
    frozen_ = true;
    freeze_step_ = last_step_;
    after_ = value;
  }

  bool empty() const { return samples_ == 0; }
  bool frozen() const { return frozen_; }
  long long freeze_step() const { return freeze_step_; }    // 0 while not frozen
  double after() const { return after_; }                   // 0 while not frozen
  double value() const { return value_; }                   // 0 before the first sample
  long long step() const { return step_; }                  // -1 before the first sample
  long long samples() const { return samples_; }
  long long last_step() const { return last_step_; }
  int ncompanions() const { return static_cast<int>(at_.size()); }
  static int state_size(int ncompanions) { return NSTATE + ncompanions; }
  double companion(int k) const { return at_[k]; }    // 0 before the first sample

  // the whole state (restart files): value, step, samples, last step, freeze step, value
  // since, companions
  std::vector<double> pack() const
  {
    std::vector<double> s{value_,
                          static_cast<double>(step_),
                          static_cast<double>(samples_),
                          static_cast<double>(last_step_),
                          frozen_ ? static_cast<double>(freeze_step_) : -1.0,
                          after_};
    s.insert(s.end(), at_.begin(), at_.end());
    return s;
  }
  // false if `n` does not match this peak's number of companions
  bool unpack(const double *s, int n)
  {
    if (n != NSTATE + ncompanions()) return false;
    value_ = s[0];
    step_ = static_cast<long long>(s[1]);
    samples_ = static_cast<long long>(s[2]);
    last_step_ = static_cast<long long>(s[3]);
    frozen_ = s[4] >= 0.0;
    freeze_step_ = frozen_ ? static_cast<long long>(s[4]) : 0;
    after_ = s[5];
    for (size_t k = 0; k < at_.size(); k++) at_[k] = s[NSTATE + k];
    return true;
  }

 private:
  static constexpr int NSTATE = 6;
  double value_ = 0.0, after_ = 0.0;
  long long step_ = -1, samples_ = 0, last_step_ = -1, freeze_step_ = 0;
  bool frozen_ = false;
  std::vector<double> at_;
};

}    // namespace ROCKDEM

#endif
