#include "viewer_state.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <iterator>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>

#include "analysis/run_json.hpp"
#include "picture_inputs.hpp"
#include "thread_priority.hpp"

namespace keyscope::viewer {

const PositionMatrix& ExtractionView::reconstruction() const {
  static const PositionMatrix none;
  return run ? run->reconstruction : none;
}

base::KeySet key_difference(const base::KeySet& a, const base::KeySet& b) {
  base::KeySet out;
  std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

namespace {

bool contains(const base::KeySet& keys, int frame) { return std::binary_search(keys.begin(), keys.end(), frame); }

bool erase(base::KeySet& keys, int frame) {
  const auto it = std::lower_bound(keys.begin(), keys.end(), frame);
  if (it == keys.end() || *it != frame) return false;
  keys.erase(it);
  return true;
}

void insert(base::KeySet& keys, int frame) {
  const auto it = std::lower_bound(keys.begin(), keys.end(), frame);
  if (it == keys.end() || *it != frame) keys.insert(it, frame);
}

}  // namespace

base::KeySet KeyEdits::forced() const {
  base::KeySet out;
  std::set_union(pinned.begin(), pinned.end(), added.begin(), added.end(), std::back_inserter(out));
  return out;
}

int first_turning_joint(const base::MotionData& motion) {
  for (std::size_t j = 0; j < motion.joints.size(); ++j)
    for (int column : motion.joints[j].rotation_column)
      if (column >= 0 && motion.frame_count() > 0 &&
          (motion.channels.col(column).array() != motion.channels(0, column)).any())
        return static_cast<int>(j);
  return -1;
}

// The state's run thread: one run at a time, the newest change's. Posting a run replaces one
// not yet started and cancels the one going; each result comes back tagged with its change's
// number, and the state shows only the newest change's (so a slow old run that ends after a
// newer one is dropped). A run that is not cancelled then prepares its result's pictures for
// the panels' latest layouts (set_layouts), off the frame that will swap it in. Started at the
// first post: a state that never runs in the background has no thread.
class RunThread {
 public:
  using Job = std::function<ExtractionView(RunControl&)>;
  using Prepare = std::function<PreparedPictures(const ExtractionView&, const PictureLayouts&)>;
  // A run's result and the pictures prepared with it (null: none).
  struct Finished {
    ExtractionView view;
    std::shared_ptr<const PreparedPictures> pictures;
  };

  ~RunThread() {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
      pending_.reset();
      if (running_control_) running_control_->cancelled = true;
    }
    wake_.notify_all();
    if (thread_.joinable()) thread_.join();
    for (std::thread& retired : retired_) retired.join();
  }

  // `background`: the run goes at the lowered priority (RunScheduling::background_priority).
  void post(int number, Job job, Prepare prepare, bool background = false) {
    {
      std::lock_guard lock(mutex_);
      if (running_control_) running_control_->cancelled = true;
      pending_.emplace(Posted{number, std::move(job), std::move(prepare), background});
      // A lowered thread cannot be raised again (thread_priority.hpp): a run at the normal
      // priority gets a new thread, started here from this (normal) one; the lowered thread
      // ends after its run, which the line above cancelled, and is joined at the end.
      // The new thread starts no run before the retired one's has stopped (retired_running_):
      // one run at a time, as on one thread (the clip's worker pool is not reentrant).
      if (thread_.joinable() && lowered_ && !background) {
        retired_.push_back(std::move(thread_));
        lowered_ = false;
        if (running_control_) ++retired_running_;
      }
      if (!thread_.joinable()) {
        ++generation_;
        thread_ = std::thread([this, generation = generation_] {
          name_this_thread("keyscope-run");
          loop(generation);
        });
      }
    }
    wake_.notify_all();
  }

  // Waits until run `number` is done or `ms` passed; true when its result is there.
  bool wait_for(int number, double ms) {
    std::unique_lock lock(mutex_);
    const auto done = [&] { return result_ && result_->first == number; };
    if (std::isinf(ms)) {
      finished_.wait(lock, done);
      return true;
    }
    return finished_.wait_for(lock, std::chrono::duration<double, std::milli>(ms), done);
  }

  // Run `number`'s result, once it is done; any older result is dropped on the way.
  std::optional<Finished> take(int number) {
    std::lock_guard lock(mutex_);
    if (!result_ || result_->first != number) return std::nullopt;
    std::optional<Finished> out(std::move(result_->second));
    result_.reset();
    return out;
  }

  // The layouts the next runs prepare their pictures for.
  void set_layouts(std::shared_ptr<const PictureLayouts> layouts) {
    std::lock_guard lock(mutex_);
    layouts_ = std::move(layouts);
  }

  bool idle() {
    std::lock_guard lock(mutex_);
    return !pending_ && !running_control_;
  }

  double progress() {
    std::lock_guard lock(mutex_);
    return running_control_ ? running_control_->progress.load() : 0.0;
  }

  // A result taken off the screen, freed on this thread: a long clip's run holds hundreds of
  // megabytes (the reconstruction's positions), whose pages take milliseconds to give back, time
  // the frame that swaps the next result in does not have. Without the thread (no run in the
  // background yet) it is freed here.
  void discard(ExtractionView old) {
    {
      std::lock_guard lock(mutex_);
      if (thread_.joinable() && !stopping_) {
        trash_.push_back(std::move(old));
      }
    }
    wake_.notify_all();
  }

 private:
  // The run loop of thread number `generation`; a retired thread (another generation is the
  // current one) ends at its next wake-up, taking no run and no trash.
  void loop(unsigned generation) {
    std::unique_lock lock(mutex_);
    for (;;) {
      wake_.wait(lock, [&] {
        return stopping_ || generation != generation_ || (pending_ && retired_running_ == 0) || !trash_.empty();
      });
      if (stopping_ || generation != generation_) return;
      if (!trash_.empty()) {
        std::vector<ExtractionView> freed = std::move(trash_);
        trash_.clear();
        lock.unlock();
        freed.clear();
        lock.lock();
        continue;
      }
      Posted posted = std::move(*pending_);
      pending_.reset();
      if (posted.background && !lowered_) lowered_ = lower_this_thread_priority();
      running_control_ = std::make_shared<RunControl>();
      const std::shared_ptr<RunControl> control = running_control_;
      lock.unlock();
      ExtractionView view = posted.job(*control);
      posted.job = nullptr;  // what it holds (the clip, the previous run) goes on this thread, unlocked
      // The pictures for the layouts the panels drew in last, read when the run ends: the frame
      // that swaps the result in is likely to draw the same (if not, its panels rasterize).
      lock.lock();
      const std::shared_ptr<const PictureLayouts> layouts = layouts_;
      lock.unlock();
      std::shared_ptr<const PreparedPictures> pictures;
      if (posted.prepare && layouts && !control->cancelled) {
        try {
          pictures = std::make_shared<const PreparedPictures>(posted.prepare(view, *layouts));
        } catch (const std::exception&) {  // none then: the panels rasterize in the frame
        }
      }
      posted.prepare = nullptr;
      lock.lock();
      if (running_control_ == control) running_control_.reset();
      if (!control->cancelled) result_.emplace(posted.number, Finished{std::move(view), std::move(pictures)});
      if (generation != generation_) {  // retired during this run: the new thread may start its own
        --retired_running_;
        wake_.notify_all();
      }
      finished_.notify_all();
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable finished_;
  struct Posted {
    int number = 0;
    Job job;
    Prepare prepare;  // empty: no pictures
    bool background = false;
  };
  std::optional<Posted> pending_;
  std::shared_ptr<RunControl> running_control_;  // of the run going, null when none
  std::optional<std::pair<int, Finished>> result_;
  std::shared_ptr<const PictureLayouts> layouts_;  // the panels' latest (set_layouts)
  std::vector<ExtractionView> trash_;  // results to free on the thread (discard)
  bool stopping_ = false;
  bool lowered_ = false;           // thread_ runs at the lowered priority
  unsigned generation_ = 0;        // of thread_; a retired thread has an older one
  int retired_running_ = 0;        // retired threads whose (cancelled) run has not ended yet
  std::thread thread_;
  std::vector<std::thread> retired_;  // lowered threads replaced by a normal one, joined at the end
};

ViewerState::ViewerState(ClipLoader loader, Extractor extractor, RunScheduling scheduling)
    : loader_(std::move(loader)),
      extractor_(std::move(extractor)),
      scheduling_(scheduling),
      runs_(std::make_unique<RunThread>()) {
  if (!extractor_.methods.empty()) request_.method = extractor_.methods.front();
}

ViewerState::~ViewerState() = default;
ViewerState::ViewerState(ViewerState&&) noexcept = default;
ViewerState& ViewerState::operator=(ViewerState&&) noexcept = default;

bool ViewerState::open(const std::string& path) {
  LoadResult result = loader_ ? loader_(path) : LoadResult{nullptr, path + ": no loader"};
  if (!result.clip) {
    load_error_ = result.error.empty() ? path + ": could not be loaded" : result.error;
    load_error_path_ = path;
    return false;
  }
  load_error_.clear();
  load_error_path_.clear();
  set_clip(std::move(result.clip));
  return true;
}

void ViewerState::set_clip(std::shared_ptr<const LoadedClip> clip) {
  if (!clip) return;
  clip_ = std::move(clip);
  playback_.reset(clip_->frame_count(), clip_->motion.frame_time);
  selected_cluster_ = -1;
  comparison_.clear();  // another clip's figures mean nothing here
  comparison_extraction_ = -1;
  // Weights are per joint of this skeleton: a new clip starts from the current preset (a custom
  // set of another skeleton means nothing here, so it falls back to the hierarchy default).
  if (preset_ == WeightPreset::Custom) preset_ = WeightPreset::Hierarchy;
  request_.weight_preset = preset_;
  request_.joint_weights = extractor_.preset_weights
                               ? extractor_.preset_weights(*clip_, preset_)
                               : std::vector<double>(clip_->motion.joints.size(), 1.0);
  // Key edits and their history are frames of the old clip: they mean nothing here.
  request_.edits = {};
  undo_.clear();
  redo_.clear();
  drag_joint_ = -1;
  // A new clip has no "previous" key set: nothing is marked added or removed.
  extraction_ = {};
  shown_of_this_clip_ = false;
  added_keys_.clear();
  removed_keys_.clear();
  rerun_extraction();
}

void ViewerState::set_method(const std::string& method) {
  if (method == request_.method) return;
  if (std::find(extractor_.methods.begin(), extractor_.methods.end(), method) ==
      extractor_.methods.end())
    return;
  request_.method = method;
  rerun_extraction();
}

void ViewerState::set_key_count(int keys) {
  keys = std::max(keys, 0);
  if (keys == request_.keys) return;
  request_.keys = keys;
  rerun_extraction();
}

void ViewerState::set_interpolation(extract::Interpolation interpolation) {
  if (interpolation == request_.interpolation) return;
  request_.interpolation = interpolation;
  rerun_extraction();
}

void ViewerState::set_angle_difference(extract::AngleDifference difference) {
  if (difference == request_.angle_difference) return;
  request_.angle_difference = difference;
  rerun_extraction();
}

void ViewerState::set_distance(extract::FrameMetric distance) {
  if (distance == request_.distance) return;
  request_.distance = distance;
  rerun_extraction();
}

void ViewerState::set_cluster_space(extract::ClusterSpace space) {
  if (space == request_.cluster_space) return;
  request_.cluster_space = space;
  rerun_extraction();
}

void ViewerState::set_joint_weight(int joint, double weight, bool continues_drag) {
  if (joint < 0 || joint >= static_cast<int>(request_.joint_weights.size())) return;
  weight = std::clamp(weight, 0.0, 1.0);
  if (request_.joint_weights[joint] == weight) return;
  if (!continues_drag || drag_joint_ != joint) push_undo();
  drag_joint_ = continues_drag ? joint : -1;
  request_.joint_weights[joint] = weight;
  preset_ = WeightPreset::Custom;
  request_.weight_preset = preset_;
  rerun_extraction();
}

void ViewerState::apply_weight_preset(WeightPreset preset) {
  if (!clip_ || preset == WeightPreset::Custom) return;
  std::vector<double> weights = extractor_.preset_weights
                                    ? extractor_.preset_weights(*clip_, preset)
                                    : std::vector<double>(clip_->motion.joints.size(), 1.0);
  const bool same = weights == request_.joint_weights && preset == request_.weight_preset;
  if (!same) push_undo();
  preset_ = preset;
  request_.weight_preset = preset;
  if (same) return;
  request_.joint_weights = std::move(weights);
  rerun_extraction();
}

void ViewerState::set_error_budget(double value, bool degrees) {
  value = std::isfinite(value) && value > 0.0 ? value : 0.0;
  if (value == request_.max_error && (value == 0.0 || degrees == request_.max_error_degrees)) return;
  request_.max_error = value;
  request_.max_error_degrees = degrees;
  rerun_extraction();
}

void ViewerState::compare_methods() {
  if (!clip_ || !extractor_.compare) return;
  // At the count of the newest change, and never beside a run on the clip's threads.
  finish_runs();
  const int count = static_cast<int>(extraction_.keys.size());
  const auto start = std::chrono::steady_clock::now();
  comparison_ = extractor_.compare(*clip_, request_, count);
  comparison_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  comparison_keys_ = count;
  comparison_extraction_ = extraction_count_;
}

std::string ViewerState::export_json() const {
  if (!clip_ || !extraction_.run) return {};
  return analysis::json_text(export_document());
}

nlohmann::json ViewerState::export_document() const {
  if (!clip_ || !extraction_.run) return nullptr;
  nlohmann::json json = analysis::to_json(*clip_, *extraction_.run);
  // "pinned" (the forced keys) comes from the run, as `extract --pin` writes it; what was added
  // and removed by hand has no flag of its own and only the viewer says it.
  if (!request_.edits.added.empty()) json["added"] = request_.edits.added;
  if (!request_.edits.removed.empty()) json["removed"] = request_.edits.removed;
  return json;
}

ViewerState::UndoStep ViewerState::current_step() const {
  return {request_.joint_weights, preset_, request_.edits};
}

void ViewerState::push_undo() {
  undo_.push_back(current_step());
  redo_.clear();
  drag_joint_ = -1;
}

void ViewerState::restore(const UndoStep& step) {
  request_.joint_weights = step.joint_weights;
  preset_ = step.preset;
  request_.weight_preset = step.preset;
  request_.edits = step.edits;
  drag_joint_ = -1;
  rerun_extraction();
}

void ViewerState::undo() {
  if (undo_.empty()) return;
  redo_.push_back(current_step());
  const UndoStep step = std::move(undo_.back());
  undo_.pop_back();
  restore(step);
}

void ViewerState::redo() {
  if (redo_.empty()) return;
  undo_.push_back(current_step());
  const UndoStep step = std::move(redo_.back());
  redo_.pop_back();
  restore(step);
}

void ViewerState::set_edits(KeyEdits edits) {
  if (edits == request_.edits) return;
  push_undo();
  request_.edits = std::move(edits);
  rerun_extraction();
}

void ViewerState::toggle_pin(int frame) {
  KeyEdits edits = request_.edits;
  if (erase(edits.added, frame) || erase(edits.pinned, frame)) {
    // taken back
  } else if (contains(extraction_.keys, frame)) {
    insert(edits.pinned, frame);
  } else {
    return;
  }
  set_edits(std::move(edits));
}

void ViewerState::add_key_at_playhead() {
  if (!clip_) return;
  const int frame = playback_.frame();
  KeyEdits edits = request_.edits;
  if (erase(edits.removed, frame)) {
    // the found key comes back
  } else if (contains(extraction_.keys, frame)) {
    if (contains(edits.pinned, frame) || contains(edits.added, frame)) return;
    insert(edits.pinned, frame);
  } else {
    insert(edits.added, frame);
  }
  set_edits(std::move(edits));
}

void ViewerState::remove_key_at_playhead() {
  if (!clip_) return;
  const int frame = playback_.frame();
  if (frame <= 0 || frame >= clip_->frame_count() - 1) return;  // the ends stay keys
  KeyEdits edits = request_.edits;
  if (!erase(edits.added, frame)) {
    if (!contains(extraction_.keys, frame)) return;
    erase(edits.pinned, frame);
    insert(edits.removed, frame);
  }
  set_edits(std::move(edits));
}

void ViewerState::select_cluster(int cluster) {
  const int count = static_cast<int>(extraction_.clusters.size());
  selected_cluster_ = cluster >= 0 && cluster < count ? cluster : -1;
}

void ViewerState::jump_to_key(int key_index) {
  if (key_index < 0 || key_index >= static_cast<int>(extraction_.keys.size())) return;
  playback_.seek(extraction_.keys[key_index]);
}

void ViewerState::jump_to_adjacent_key(int direction) {
  const auto& keys = extraction_.keys;
  if (keys.empty()) return;
  const int frame = playback_.frame();
  if (direction > 0) {
    auto it = std::upper_bound(keys.begin(), keys.end(), frame);
    if (it != keys.end()) playback_.seek(*it);
  } else {
    auto it = std::lower_bound(keys.begin(), keys.end(), frame);
    if (it != keys.begin()) playback_.seek(*std::prev(it));
  }
}

std::shared_ptr<const ExtractionView> ViewerState::lent_previous() const {
  // The shown result lends what does not change (its run is immutable, shared with the thread).
  if (extraction_count_ == 0 || extraction_.run == nullptr) return nullptr;
  auto lent = std::make_shared<ExtractionView>();
  lent->method = extraction_.method;
  lent->keys = extraction_.keys;
  lent->run = extraction_.run;
  return lent;
}

void ViewerState::rerun_extraction() {
  if (!clip_ || !extractor_.run) return;
  std::shared_ptr<const ExtractionView> previous = lent_previous();
  const int number = ++requested_run_;
  run_pending_ = true;
  run_started_ = std::chrono::steady_clock::now();
  const double wait = clip_->frame_count() < scheduling_.long_clip_frames ? scheduling_.wait_ms
                                                                          : scheduling_.long_wait_ms;
  if (std::isinf(wait) && runs_->idle()) {
    // Nothing in the background to wait for: run here (no thread, no hand-over).
    RunControl control;
    ExtractionView next = extractor_.run_controlled
                              ? extractor_.run_controlled(*clip_, request_, previous.get(), control)
                              : extractor_.run(*clip_, request_, previous.get());
    run_pending_ = false;
    last_run_wall_ms_ = run_elapsed_ms();
    show(std::move(next));
    return;
  }
  // The job owns copies of everything it reads: the clip may be replaced, the request changed,
  // the state even destroyed (which cancels and joins first) while it runs.
  runs_->post(number, [run = extractor_.run, run_controlled = extractor_.run_controlled, clip = clip_,
                       request = request_, previous](RunControl& control) {
    try {
      return run_controlled ? run_controlled(*clip, request, previous.get(), control)
                            : run(*clip, request, previous.get());
    } catch (const std::exception& error) {  // not to end the thread: shown as the run's error
      ExtractionView failed;
      failed.method = request.method;
      failed.error = error.what();
      return failed;
    }
  },
  // Its pictures, marked against the keys shown now (the ones show() will diff against: no
  // other result is shown before this change's).
  [clip = clip_, edits = request_.edits,
   shown = shown_of_this_clip_ ? std::optional<base::KeySet>(extraction_.keys) : std::nullopt](
      const ExtractionView& next, const PictureLayouts& layouts) {
    return prepare_pictures(layouts, *clip, next, edits, shown ? &*shown : nullptr);
  },
  scheduling_.background_priority && clip_->frame_count() >= scheduling_.long_clip_frames);
  if (wait > 0.0) runs_->wait_for(number, wait);
  poll_runs();
}

bool ViewerState::poll_runs() {
  if (!run_pending_) return false;
  std::optional<RunThread::Finished> next = runs_->take(requested_run_);
  if (!next) return false;
  run_pending_ = false;
  last_run_wall_ms_ = run_elapsed_ms();
  show(std::move(next->view));
  prepared_pictures_ = std::move(next->pictures);
  return true;
}

void ViewerState::finish_runs() {
  if (!run_pending_) return;
  runs_->wait_for(requested_run_, std::numeric_limits<double>::infinity());
  poll_runs();
}

void ViewerState::set_picture_layouts(const PictureLayouts& layouts) {
  if (picture_layouts_ && *picture_layouts_ == layouts) return;
  picture_layouts_ = std::make_shared<const PictureLayouts>(layouts);
  runs_->set_layouts(picture_layouts_);
}

double ViewerState::run_progress() const { return run_pending_ ? runs_->progress() : 0.0; }

double ViewerState::run_elapsed_ms() const {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - run_started_).count();
}

void ViewerState::show(ExtractionView next) {
  if (shown_of_this_clip_) {
    added_keys_ = key_difference(next.keys, extraction_.keys);
    removed_keys_ = key_difference(extraction_.keys, next.keys);
  }
  const bool first_of_clip = !shown_of_this_clip_;
  shown_of_this_clip_ = true;
  ExtractionView old = std::exchange(extraction_, std::move(next));
  runs_->discard(std::move(old));
  prepared_pictures_.reset();  // the old result's
  ++extraction_count_;
  if (selected_cluster_ >= static_cast<int>(extraction_.clusters.size())) selected_cluster_ = -1;
  if (first_of_clip) warm_up_runs();
}

void ViewerState::warm_up_runs() {
  // Only where a change's frame waits for its run (a short clip, a finite wait: the window's
  // scheduling); a long clip's run would only hold the thread up (its keys never land in the
  // frame of the change anyway).
  if (!scheduling_.warm_up || !clip_ || !extractor_.run || clip_->frame_count() >= scheduling_.long_clip_frames ||
      std::isinf(scheduling_.wait_ms))
    return;
  // Number 0: no change has it (the first is 1), so its result is never taken; the job returns
  // an empty view, its real result freed on the run thread, where the next run reuses the memory.
  runs_->post(0, [run = extractor_.run, run_controlled = extractor_.run_controlled, clip = clip_, request = request_,
                  previous = lent_previous()](RunControl& control) {
    try {  // cancelled (it stops early) by the first change, whose run then starts at once
      ExtractionView warm = run_controlled ? run_controlled(*clip, request, previous.get(), control)
                                           : run(*clip, request, previous.get());
    } catch (const std::exception&) {  // the same request's error shows when a change runs it
    }
    return ExtractionView{};
  }, nullptr);
}

}  // namespace keyscope::viewer
