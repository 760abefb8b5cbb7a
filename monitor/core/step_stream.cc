#include "monitor/core/step_stream.h"

#include <algorithm>

namespace roadrig::monitor {

namespace {
std::string Steps(std::uint64_t first, std::uint64_t last) {
  return first == last ? "step " + std::to_string(first)
                       : "steps " + std::to_string(first) + "-" + std::to_string(last);
}
}  // namespace

StepStream::Kind StepStream::Feed(std::uint64_t step) {
  ++samples_;
  if (step == next_) {
    ++next_;
    return Kind::kInOrder;
  }
  if (step > next_) {
    ++gaps_;
    missing_ += step - next_;
    Note(Steps(next_, step - 1) + " missing");
    if (open_.size() == kMaxOpenRanges) open_.erase(open_.begin());
    open_.push_back({next_, step - 1});
    next_ = step + 1;
    return Kind::kAfterGap;
  }
  // Behind the stream: a step that was missing arrives late, or one seen already comes again.
  if (TakeFromMissing(step)) {
    ++out_of_order_;
    --missing_;
    Note("step " + std::to_string(step) + " after step " + std::to_string(next_ - 1));
    return Kind::kOutOfOrder;
  }
  ++duplicates_;
  Note("step " + std::to_string(step) + " twice");
  return Kind::kDuplicate;
}

bool StepStream::TakeFromMissing(std::uint64_t step) {
  auto it = std::lower_bound(open_.begin(), open_.end(), step,
                             [](const Range& r, std::uint64_t s) { return r.last < s; });
  if (it == open_.end() || it->first > step) return false;
  if (it->first == it->last) {
    open_.erase(it);
  } else if (step == it->first) {
    ++it->first;
  } else if (step == it->last) {
    --it->last;
  } else {
    const Range tail{step + 1, it->last};
    it->last = step - 1;
    open_.insert(it + 1, tail);
    if (open_.size() > kMaxOpenRanges) open_.erase(open_.begin());
  }
  return true;
}

void StepStream::Finish(std::uint64_t last) {
  if (next_ > last) return;
  ++gaps_;
  missing_ += last + 1 - next_;
  Note(Steps(next_, last) + " missing (the end)");
  next_ = last + 1;
}

void StepStream::Note(std::string text) {
  if (notes_.size() < kMaxNotes) notes_.push_back(std::move(text));
}

}  // namespace roadrig::monitor
