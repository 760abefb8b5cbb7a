#pragma once
// Completeness of one step-numbered topic as a recorder sees it: every step of 0..N present once
// and in order. Counts gaps (steps missing), duplicates and out-of-order samples, and keeps the
// first few of each as text for summary.json. Flat memory however long the run: the steps still
// missing are kept as ranges, at most kMaxOpenRanges of them (older ones are then given up as
// missing for good, and a late sample for one of them is then counted as a duplicate).

#include <cstdint>
#include <string>
#include <vector>

namespace roadrig::monitor {

class StepStream {
 public:
  /// What one sample was.
  enum class Kind { kInOrder, kAfterGap, kDuplicate, kOutOfOrder };

  static constexpr std::size_t kMaxOpenRanges = 4096;
  static constexpr std::size_t kMaxNotes = 8;

  /// `first_expected`: the step the stream should start at (0, or where a late joiner joined:
  /// then the steps before it are not this recording's gap but the summary's "joined at").
  explicit StepStream(std::uint64_t first_expected = 0) : next_(first_expected) {}

  Kind Feed(std::uint64_t step);
  /// The stream ended at step `last` (N): any step up to it not seen is missing.
  void Finish(std::uint64_t last);

  std::uint64_t samples() const { return samples_; }
  /// Steps missing (each counted once; a missing step that arrived late is not missing).
  std::uint64_t missing() const { return missing_; }
  /// Runs of consecutive steps missing (a run filled by late samples is no longer a gap).
  std::uint64_t gaps() const { return open_.size() + given_up_; }
  std::uint64_t duplicates() const { return duplicates_; }
  std::uint64_t out_of_order() const { return out_of_order_; }
  bool complete() const { return missing_ == 0 && duplicates_ == 0 && out_of_order_ == 0; }
  /// After Finish, the first kMaxNotes problems: the runs still missing ("steps 100-149
  /// missing"), then duplicates and late samples as they came ("step 7 twice", "step 120 after
  /// step 150").
  const std::vector<std::string>& notes() const { return notes_; }

 private:
  struct Range {
    std::uint64_t first;
    std::uint64_t last;  // inclusive
  };
  void Note(std::string text);
  bool TakeFromMissing(std::uint64_t step);

  std::uint64_t next_ = 0;  // the next step in order
  std::uint64_t samples_ = 0;
  std::uint64_t missing_ = 0;
  std::uint64_t given_up_ = 0;  // missing runs dropped from open_ by its bound
  std::uint64_t duplicates_ = 0;
  std::uint64_t out_of_order_ = 0;
  std::vector<Range> open_;  // steps still missing, in increasing order
  std::vector<std::string> notes_;
};

}  // namespace roadrig::monitor
