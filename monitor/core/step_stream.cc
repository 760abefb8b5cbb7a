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
    missing_ += step - next_;
    if (open_.size() == kMaxOpenRanges) {
      open_.erase(open_.begin());
      ++given_up_;
    }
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
    if (open_.size() > kMaxOpenRanges) {
      open_.erase(open_.begin());
      ++given_up_;
    }
  }
  return true;
}

void StepStream::Finish(std::uint64_t last) {
  if (next_ <= last) {
    missing_ += last + 1 - next_;
    if (open_.size() == kMaxOpenRanges) {
      open_.erase(open_.begin());
      ++given_up_;
    }
    open_.push_back({next_, last});
    next_ = last + 1;
  }
  // The runs still missing lead the notes, then the events.
  std::vector<std::string> notes;
  if (given_up_ > 0) notes.push_back(std::to_string(given_up_) + " earlier runs of steps missing");
  for (const Range& r : open_) {
    if (notes.size() == kMaxNotes) break;
    notes.push_back(Steps(r.first, r.last) + " missing");
  }
  for (std::string& n : notes_) {
    if (notes.size() == kMaxNotes) break;
    notes.push_back(std::move(n));
  }
  notes_ = std::move(notes);
}

void StepStream::Note(std::string text) {
  if (notes_.size() < kMaxNotes) notes_.push_back(std::move(text));
}

}  // namespace roadrig::monitor
