// The contacts' checkpoint state (ContactEffect::save_state / load_state, contact_effect.h):
// the list's build positions, the contact history and the rebuild test's shift, restored
// before the next step.
#include <string>

#include "common/errors.h"
#include "dem/contact_effect.h"

namespace bedlab::dem {

namespace {
std::vector<double> flatten(const std::vector<Vec3>& x) {
  std::vector<double> out(3 * x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    for (int c = 0; c < 3; ++c) out[3 * i + c] = x[i][c];
  return out;
}
}  // namespace

void ContactEffect::save_state(EffectState& s) {
  if (restore_pending_) {  // saved again before any step: what was loaded is still the state
    s["contacts/build_positions"] = flatten(restore_pos_);
    s["contacts/history"] = restore_history_;
    s["contacts/rebuild_shift"] = {restore_shift_.x, restore_shift_.y, restore_shift_.z};
    return;
  }
  s["contacts/build_positions"] = flatten(nl_.build_positions());
  s["contacts/history"] = nl_.history_records();
  s["contacts/rebuild_shift"] = {shift_.x, shift_.y, shift_.z};
}

void ContactEffect::load_state(const EffectState& s) {
  auto pos = s.find("contacts/build_positions"), hist = s.find("contacts/history");
  if (pos == s.end() || hist == s.end()) return;  // an older checkpoint: list from the current positions, no history
  if (pos->second.size() != 3 * nl_.size())
    throw InputError("checkpoint", "\"contacts/build_positions\" holds " + std::to_string(pos->second.size()) +
                                       " values, the checkpoint's " + std::to_string(nl_.size()) + " particles need " +
                                       std::to_string(3 * nl_.size()));
  restore_pos_.resize(pos->second.size() / 3);
  for (std::size_t i = 0; i < restore_pos_.size(); ++i)
    restore_pos_[i] = {pos->second[3 * i], pos->second[3 * i + 1], pos->second[3 * i + 2]};
  restore_history_ = hist->second;
  restore_shift_ = Vec3{};  // (a checkpoint without it: the test's shift starts at zero)
  auto shift = s.find("contacts/rebuild_shift");
  if (shift != s.end()) {
    if (shift->second.size() != 3)
      throw InputError("checkpoint", "\"contacts/rebuild_shift\" holds " + std::to_string(shift->second.size()) +
                                         " values, it needs 3");
    restore_shift_ = {shift->second[0], shift->second[1], shift->second[2]};
  }
  restore_pending_ = true;
}

// The list the checkpointed run had, with its contact history (load_state), before the next step.
void ContactEffect::restore_if_pending(const Particles& p, int threads) {
  if (!restore_pending_) return;
  restore_pending_ = false;
  nl_.restore(p, restore_pos_, restore_history_, threads);
  after_build(p, threads);
  shift_ = restore_shift_;  // the rebuild test's shift as the run had it
  restore_pos_.clear();
  restore_history_.clear();
}

}  // namespace bedlab::dem
