#include "algo/tracking/multi_landmark_tracker.hpp"

#include "algo/recognition/class_membership.hpp"
#include "algo/tracking/validated_tracker.hpp"
#include "tuning/window_size_rule.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace omninav {

const char* to_string(LandmarkTrack::Status status) {
  switch (status) {
    case LandmarkTrack::tracking: return "tracking";
    case LandmarkTrack::lost: return "lost";
    case LandmarkTrack::occluded: return "occluded";
    case LandmarkTrack::outside: return "outside";
    case LandmarkTrack::not_found: return "not_found";
  }
  return "unknown";
}

const Eigen::Vector2d* PosePrediction::find(int landmark_id) const {
  for (const auto& [id, pixel] : pixels) {
    if (id == landmark_id) return &pixel;
  }
  return nullptr;
}

struct MultiLandmarkTracker::Slot {
  LandmarkTrack track;
  ColorBox color;
  std::unique_ptr<SingleTargetTracker> tracker;
  bool has_track = false;     // the tracker follows it this frame
  bool seen = false;          // track.center holds a real last position
  int frames_missing = 0;
  int members_at_fit = 0;     // class members in the window when the track was (re)started or refitted
};

MultiLandmarkTracker::MultiLandmarkTracker(const LandmarkMap& map, const CameraModel& camera,
                                           MultiLandmarkTrackerConfig config)
    : camera_(&camera), config_(std::move(config)), recognizer_([&] {
        RecognizerConfig r = config_.recognizer;
        r.window_px = config_.window_px;
        if (config_.auto_window) {
          r.window_px = TUNING_WINDOW_START_PX;
          r.max_window_px = std::max(r.max_window_px, TUNING_WINDOW_MAX_PX);
        }
        return r;
      }()) {
  for (size_t i = 0; i < map.landmarks.size(); ++i) {
    const Landmark& lm = map.landmarks[i];
    const ColorBox* box = map.find_color(lm.color);
    if (!box) throw std::invalid_argument("landmark " + std::to_string(lm.id) + " has undefined colour '" + lm.color + "'");
    auto slot = std::make_unique<Slot>();
    slot->track.landmark_id = lm.id;
    slot->track.color = lm.color;
    slot->color = *box;
    TrackerOptions options = config_.tracker;
    options.seed = config_.tracker.seed + i;
    // every kind through the same validity test (validated_tracker.hpp), the FMEPF included
    slot->tracker = std::make_unique<ValidatedTracker>(make_tracker(config_.tracker_kind, options), options.min_score,
                                                       options.bins_per_axis);
    slots_.push_back(std::move(slot));
  }
}

MultiLandmarkTracker::~MultiLandmarkTracker() = default;

bool MultiLandmarkTracker::inside_usable_area(const Eigen::Vector2d& pixel) const {
  if (!std::isfinite(pixel.x()) || !std::isfinite(pixel.y())) return false;
  if (pixel.x() < 0 || pixel.y() < 0 || pixel.x() > camera_->width() - 1 || pixel.y() > camera_->height() - 1) return false;
  const auto ray = camera_->unproject(pixel);
  return ray && CameraModel::off_axis_angle(*ray) * 180.0 / M_PI <= config_.max_omega_deg;
}

std::vector<LandmarkTrack> MultiLandmarkTracker::step(const Frame& frame, const PosePrediction* prediction) {
  for (auto& s : slots_) s->track.reacquired_this_frame = false;
  // The trackers work on the colour image, which lags the geometric (luma) image by the video
  // chain's chroma delay: predictions move into it, tracked centres move out of it.
  const double lag = config_.chroma_delay_px;
  PosePrediction in_colour;
  if (prediction && lag != 0.0) {
    in_colour = *prediction;
    for (auto& [id, pixel] : in_colour.pixels) pixel.x() += lag;
    prediction = &in_colour;
  }
  update_tracks(frame, prediction);
  resolve_identity_conflicts(prediction);
  recognize_missing(frame, prediction);
  std::vector<LandmarkTrack> out;
  out.reserve(slots_.size());
  for (const auto& s : slots_) {
    out.push_back(s->track);
    if (s->seen) out.back().center.x() -= lag;
  }
  return out;
}

void MultiLandmarkTracker::update_tracks(const Frame& frame, const PosePrediction* /*prediction*/) {
  for (auto& s : slots_) {
    if (!s->has_track) continue;
    const TrackResult r = s->tracker->update(frame);
    const Eigen::Vector2d centre(r.box.cx, r.box.cy);
    s->track.score = r.score;
    if (!inside_usable_area(centre)) {
      s->has_track = false;
      s->track.status = LandmarkTrack::outside;
      s->track.center = centre;
    } else if (!r.valid || !holds_its_colour(frame, *s, centre)) {
      s->has_track = false;  // covered or lost: back to recognition (sec. 5.3, 6.3)
      s->track.status = LandmarkTrack::occluded;
    } else {
      s->track.status = LandmarkTrack::tracking;
      s->track.center = config_.class_centroid ? class_centroid(frame, *s, centre) : centre;
      s->frames_missing = 0;
      if (config_.auto_window) refit_window(frame, *s);
    }
  }
}

double MultiLandmarkTracker::identity_gate(const Slot& s) const {
  // A prediction extrapolated from a fix that was itself off (a landmark half covered when it was
  // re-acquired) drifts away from where the landmark is; so the gate widens, from
  // regate_after_frames missing frames on, by its own size every regate_after_frames, to
  // max_gate_factor times.
  if (config_.regate_after_frames <= 0) return config_.identity_gate_px;
  const int late = std::max(0, s.frames_missing - config_.regate_after_frames);
  const double factor = std::min(config_.max_gate_factor, 1.0 + static_cast<double>(late) / config_.regate_after_frames);
  return config_.identity_gate_px * factor;
}

int MultiLandmarkTracker::class_members(const Frame& frame, const Slot& s, const Eigen::Vector2d& centre) const {
  const int side = s.track.window_px;
  const cv::Rect window(static_cast<int>(std::lround(centre.x() - 0.5 * (side - 1))),
                        static_cast<int>(std::lround(centre.y() - 0.5 * (side - 1))), side, side);
  const ClassMembership members(frame, s.color, config_.recognizer.box_tolerance, window);
  return members.count(members.area());
}

Eigen::Vector2d MultiLandmarkTracker::class_centroid(const Frame& frame, const Slot& s, const Eigen::Vector2d& centre) const {
  // The recognizer's measure (feature_shift_recognizer.cpp, Step 2): mean shift of the class
  // members' centroid in the window, from the tracker's centre.
  const int side = s.track.window_px;
  const int reach = side;  // the members within one window of the start: the blob, not a neighbour
  const cv::Rect area(static_cast<int>(std::lround(centre.x())) - reach, static_cast<int>(std::lround(centre.y())) - reach,
                      2 * reach + 1, 2 * reach + 1);
  const ClassMembership members(frame, s.color, config_.recognizer.box_tolerance, area);
  Eigen::Vector2d c = centre;
  for (int i = 0; i < config_.recognizer.mean_shift_iterations; ++i) {
    Eigen::Vector2d next = c;
    const cv::Rect window(static_cast<int>(std::lround(c.x() - 0.5 * (side - 1))),
                          static_cast<int>(std::lround(c.y() - 0.5 * (side - 1))), side, side);
    if (members.centroid(window, &next) == 0) break;
    const bool settled = (next - c).squaredNorm() < 0.05 * 0.05;  // squared: the firmware takes no sqrt
    c = next;
    if (settled) break;
  }
  return c;
}

bool MultiLandmarkTracker::holds_its_colour(const Frame& frame, const Slot& s, const Eigen::Vector2d& centre) const {
  // The map names the landmark's colour class: a window that has lost most of the class members it
  // held when it was fitted follows something else, whatever the tracker's own score says (a
  // tracker whose histogram cannot tell the landmark's colour from the ceiling's - purple's
  // (140, 135) and grey's (128, 128) share the (U >> 4, V >> 4) bin - drifts onto the ceiling with
  // a score near 1).
  if (config_.min_member_share <= 0.0) return true;
  return class_members(frame, s, centre) >= config_.min_member_share * s.members_at_fit;
}

int MultiLandmarkTracker::span(const Slot& s) const {
  return config_.auto_window ? std::max(config_.window_px, s.track.window_px) : config_.window_px;
}

int MultiLandmarkTracker::fitted_side(const Detection& d) const { return tuning_window_side(std::lround(d.extent_px)); }

void MultiLandmarkTracker::refit_window(const Frame& frame, Slot& s) {
  // The blob's extent over twice the current window (the recognizer's compactness window): all of
  // it while it fits, and enough to grow past it when it does not (the extent then spans the area,
  // so the refitted side grows by more than the hysteresis).
  const int side = s.track.window_px;
  const int reach = side;
  const cv::Rect area(static_cast<int>(std::lround(s.track.center.x())) - reach,
                      static_cast<int>(std::lround(s.track.center.y())) - reach, 2 * reach + 1, 2 * reach + 1);
  const ClassMembership members(frame, s.color, config_.recognizer.box_tolerance, area);
  const int fitted = tuning_window_side(std::lround(members.major_extent(members.area())));
  if (std::abs(fitted - side) * 100 <= TUNING_WINDOW_REFIT_PERCENT * side) return;
  s.tracker->init(frame, {s.track.center.x(), s.track.center.y(), static_cast<double>(fitted), static_cast<double>(fitted)});
  s.track.window_px = fitted;
  s.members_at_fit = class_members(frame, s, s.track.center);
}

void MultiLandmarkTracker::resolve_identity_conflicts(const PosePrediction* prediction) {
  // Two trackers of one colour on one blob: keep the one the map supports (nearest prediction,
  // else the higher score); the other goes back to recognition.
  auto misfit = [&](const Slot& s) {
    const Eigen::Vector2d* p = prediction ? prediction->find(s.track.landmark_id) : nullptr;
    return p ? (*p - s.track.center).norm() : -s.track.score;
  };
  for (auto& a : slots_) {
    for (auto& b : slots_) {
      if (a == b || !a->has_track || !b->has_track || a->track.color != b->track.color) continue;
      if ((a->track.center - b->track.center).norm() >= std::max(span(*a), span(*b))) continue;
      Slot& loser = misfit(*a) > misfit(*b) ? *a : *b;
      loser.has_track = false;
      loser.track.status = LandmarkTrack::lost;
    }
  }
}

void MultiLandmarkTracker::recognize_missing(const Frame& frame, const PosePrediction* prediction) {
  std::vector<std::string> colours;
  for (const auto& s : slots_) {
    if (s->has_track) continue;
    ++s->frames_missing;
    const Eigen::Vector2d* p = prediction ? prediction->find(s->track.landmark_id) : nullptr;
    if (prediction && (!p || !inside_usable_area(*p))) {
      // the map says it is out of the usable area (no pixel: out of view altogether)
      s->track.status = LandmarkTrack::outside;
      continue;
    }
    // Predicted back inside the usable area: search for it again (else `outside` would stick).
    if (p && s->track.status == LandmarkTrack::outside) s->track.status = LandmarkTrack::not_found;
    if (std::find(colours.begin(), colours.end(), s->track.color) == colours.end()) colours.push_back(s->track.color);
  }
  // Recognition's share of the frame (tuning/omninav_tuning.h, TUNING_RECOGNITION_BUDGET_PX): the
  // colours are searched in turn, beginning with the one the last frame's budget stopped at, until
  // the next one's search area would overdraw what the tracks leave; at least one a frame.
  const auto resume = std::find(colours.begin(), colours.end(), resume_colour_);
  if (resume != colours.end()) std::rotate(colours.begin(), resume, colours.end());
  resume_colour_.clear();
  long budget_left = config_.recognition_budget_px;
  for (const auto& s : slots_) budget_left -= s->has_track ? config_.recognition_px_per_track : 0;
  bool searched_any = false;
  for (const std::string& colour : colours) {
    std::vector<Slot*> waiting, tracked;
    for (auto& s : slots_) {
      if (s->track.color != colour) continue;
      if (s->has_track) {
        tracked.push_back(s.get());
      } else if (s->track.status != LandmarkTrack::outside || !prediction) {
        waiting.push_back(s.get());
      }
    }
    if (waiting.empty()) continue;
    // With every waiting landmark predicted, only their gates need searching (Fig. 9: map-aided)
    cv::Rect area, first_gate;
    Eigen::Vector2d centre = camera_->principal_point();
    bool all_predicted = true;
    for (const Slot* s : waiting) {
      const Eigen::Vector2d* p = prediction ? prediction->find(s->track.landmark_id) : nullptr;
      if (!p) {
        all_predicted = false;
        break;
      }
      const int reach = static_cast<int>(std::ceil(identity_gate(*s))) + span(*s);
      const cv::Rect gate(static_cast<int>(std::floor(p->x())) - reach, static_cast<int>(std::floor(p->y())) - reach,
                          2 * reach + 1, 2 * reach + 1);
      area = area.area() > 0 ? (area | gate) : gate;
      if (s == waiting.front()) centre = *p, first_gate = gate;
    }
    // The blobs this colour's tracks follow are set aside, so the detections go to waiting ones.
    std::vector<FollowedBlob> followed;
    for (const Slot* t : tracked) followed.push_back({t->track.center, span(*t)});
    const cv::Rect whole(0, 0, frame.width(), frame.height());
    if (!all_predicted) area = whole;
    long pixels = static_cast<long>((area & whole).area());
    if (!searched_any && all_predicted && pixels > budget_left) {
      // The share is spent (the tracks took it): this frame searches the first waiting landmark's
      // gate alone, so that recognizing one more landmark costs a gate, not the whole colour.
      area = first_gate;
      pixels = static_cast<long>((area & whole).area());
    }
    if (searched_any && pixels > budget_left) {
      resume_colour_ = colour;  // this colour and those after it wait for the next frame
      break;
    }
    budget_left -= pixels;
    searched_any = true;
    std::vector<Detection> found = recognizer_.detect(frame, waiting.front()->color, centre, area, followed);
    found.erase(std::remove_if(found.begin(), found.end(),
                               [&](const Detection& d) {
                                 if (!inside_usable_area(d.center)) return true;
                                 for (const Slot* t : tracked) {
                                   if ((t->track.center - d.center).norm() < span(*t)) return true;  // already followed
                                 }
                                 return false;
                               }),
                found.end());
    std::vector<bool> used(found.size(), false);
    auto start = [&](Slot& s, size_t k) {
      used[k] = true;
      const Detection& d = found[k];
      const double side = config_.auto_window ? static_cast<double>(fitted_side(d))
                          : config_.window_per_blob_size > 0.0
                               ? std::clamp(std::round(config_.window_per_blob_size * d.size_px),
                                            static_cast<double>(config_.min_window_px), static_cast<double>(config_.window_px))
                               : static_cast<double>(config_.window_px);
      s.track.window_px = static_cast<int>(side);
      s.tracker->init(frame, {d.center.x(), d.center.y(), side, side});
      s.members_at_fit = class_members(frame, s, d.center);
      s.has_track = true;
      s.seen = true;
      s.frames_missing = 0;
      s.track.center = d.center;
      s.track.score = d.score;
      s.track.status = LandmarkTrack::tracking;
      s.track.reacquired_this_frame = true;
    };
    // 1. map-aided identity: nearest (prediction, detection) pairs first, within the gate
    while (true) {
      double best = std::numeric_limits<double>::infinity();
      Slot* best_slot = nullptr;
      size_t best_k = 0;
      for (Slot* s : waiting) {
        const Eigen::Vector2d* p = prediction ? prediction->find(s->track.landmark_id) : nullptr;
        if (s->has_track || !p) continue;
        const double gate = identity_gate(*s);
        for (size_t k = 0; k < found.size(); ++k) {
          const double dist = (found[k].center - *p).norm();
          if (!used[k] && dist <= gate && dist < best) best = dist, best_slot = s, best_k = k;
        }
      }
      if (!best_slot) break;
      start(*best_slot, best_k);
    }
    // 2. without a prediction: a landmark seen before takes the detection nearest its last centre,
    //    one never seen takes the best remaining score (identity is ambiguous for repeated colours
    //    until the navigator has a pose)
    for (Slot* s : waiting) {
      if (s->has_track || (prediction && prediction->find(s->track.landmark_id))) continue;
      size_t pick = found.size();
      double best = std::numeric_limits<double>::infinity();
      for (size_t k = 0; k < found.size(); ++k) {
        if (used[k]) continue;
        const double cost = s->seen ? (found[k].center - s->track.center).norm() : static_cast<double>(k);
        if (cost < best) best = cost, pick = k;
      }
      if (pick < found.size()) start(*s, pick);
    }
    for (Slot* s : waiting) {
      if (s->has_track) continue;
      if (!s->seen) {
        s->track.status = LandmarkTrack::not_found;
      } else if (s->track.status == LandmarkTrack::occluded && s->frames_missing > config_.occluded_frames) {
        s->track.status = LandmarkTrack::lost;
      }
    }
  }
}

}  // namespace omninav
