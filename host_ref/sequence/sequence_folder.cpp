#include "host_ref/sequence/sequence_folder.hpp"

#include "host_ref/common/user_error.hpp"
#include "host_ref/io/camera_file.hpp"
#include "host_ref/io/map_file.hpp"
#include "host_ref/io/text_file.hpp"
#include "host_ref/sequence/uyvy_convert.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <cstdint>
#include <cstdio>
#include <filesystem>

namespace omninav {
namespace fs = std::filesystem;
namespace {

std::string in_dir(const std::string& dir, const std::string& name) { return (fs::path(dir) / name).string(); }

void prepare_folder(const std::string& dir, bool force) {
  std::error_code ec;
  if (fs::exists(dir) && !fs::is_directory(dir)) throw UserError(dir + ": exists and is not a folder");
  if (fs::is_directory(dir) && !fs::is_empty(dir)) {
    if (!force && !fs::exists(in_dir(dir, kMetaFile)))
      throw UserError(dir + ": an unfinished sequence (no " + kMetaFile + ", the render was stopped): add --force to " +
                      "replace it");
    if (!force) throw UserError(dir + ": folder exists and is not empty (use --force to overwrite)");
    // Outputs of an earlier run that this one might not write again.
    fs::remove(in_dir(dir, kPreviewFile), ec);
    fs::remove_all(in_dir(dir, "png"), ec);
  }
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir)) throw UserError(dir + ": cannot create the folder (" + ec.message() + ")");
}

std::ofstream open_out(const std::string& path) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw UserError(path + ": cannot open for writing");
  return out;
}

}  // namespace

SequenceMeta read_sequence_meta(const std::string& dir) {
  const std::string path = in_dir(dir, kMetaFile);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_text_file(path));
  } catch (const nlohmann::json::exception& e) {
    throw UserError(path + ": not valid JSON (" + std::string(e.what()) + ")");
  }
  SequenceMeta m;
  auto field = [&](const char* key) -> const nlohmann::json& {
    if (!j.is_object() || !j.contains(key)) throw UserError(path + ": field '" + std::string(key) + "' is missing");
    return j.at(key);
  };
  try {
    m.width = field("width").get<int>();
    m.height = field("height").get<int>();
    m.fps = field("fps").get<double>();
    m.pixel_format = field("pixel_format").get<std::string>();
    m.frame_count = field("frame_count").get<int>();
    m.camera = j.value("camera", std::string(kCameraFile));
    m.map = j.value("map", std::string(kMapFile));
    m.scenario = j.value("scenario", nlohmann::json::object());
    m.seed = j.value("seed", 0ULL);
  } catch (const nlohmann::json::exception& e) {
    throw UserError(path + ": a field has the wrong type (" + std::string(e.what()) + ")");
  }
  if (m.width <= 0 || m.height <= 0 || m.width % 2 != 0)
    throw UserError(path + ": width and height must be > 0 and the width even (UYVY)");
  if (!(m.fps > 0.0)) throw UserError(path + ": fps must be > 0");
  if (m.frame_count < 0) throw UserError(path + ": frame_count must be >= 0");
  return m;
}

std::string sequence_identity(const SequenceMeta& meta) {
  const std::string text = meta.scenario.dump();
  std::uint64_t hash = 14695981039346656037ull;  // FNV-1a 64: offset basis and prime
  for (unsigned char c : text) hash = (hash ^ c) * 1099511628211ull;
  char digest[17];
  std::snprintf(digest, sizeof digest, "%016llx", static_cast<unsigned long long>(hash));
  const std::string name = meta.scenario.is_object() && meta.scenario.contains("name") && meta.scenario["name"].is_string()
                               ? meta.scenario["name"].get<std::string>()
                               : std::string("unnamed");
  return name + " (seed " + std::to_string(meta.seed) + ", " + std::to_string(meta.frame_count) + " frames, scenario " +
         digest + ")";
}

std::string sequence_camera_path(const std::string& dir, const SequenceMeta& meta) { return in_dir(dir, meta.camera); }
std::string sequence_map_path(const std::string& dir, const SequenceMeta& meta) { return in_dir(dir, meta.map); }

InputFiles input_camera_and_map(const std::string& input, const std::string& camera, const std::string& map,
                                bool map_needed) {
  if (!fs::exists(input) && input.find_first_of("*?") == std::string::npos)
    throw UserError(input + ": no such file or folder");
  InputFiles files{camera, map};
  const bool is_folder = fs::is_directory(input);
  if (is_folder && !fs::exists(fs::path(input) / kMetaFile) && fs::exists(fs::path(input) / kFramesFile))
    throw UserError(input + ": an unfinished render (no " + kMetaFile + "): render it again with --force");
  if (is_folder && fs::exists(fs::path(input) / kMetaFile) && (files.camera.empty() || files.map.empty())) {
    const SequenceMeta meta = read_sequence_meta(input);
    if (files.camera.empty()) files.camera = sequence_camera_path(input, meta);
    if (files.map.empty()) files.map = sequence_map_path(input, meta);
  }
  if (files.camera.empty()) throw UserError("--camera is required for " + input + " (not a rendered folder)");
  if (map_needed && files.map.empty()) throw UserError("--map is required for " + input + " (not a rendered folder)");
  return files;
}

SequenceWriter::SequenceWriter(const std::string& dir, const SequenceMeta& meta, const EquidistantParams& camera,
                               const LandmarkMap& map, const SequenceWriterOptions& options)
    : dir_(dir), meta_(meta), map_(map), options_(options) {
  prepare_folder(dir, options.force);
  meta_.width = camera.width;
  meta_.height = camera.height;
  meta_.pixel_format = "UYVY";
  meta_.camera = kCameraFile;
  meta_.map = kMapFile;
  save_camera_file(camera, in_dir(dir, kCameraFile));
  write_text_file(in_dir(dir, kMapFile), map_yaml(map));
  frames_ = open_out(in_dir(dir, kFramesFile));
  poses_ = open_out(in_dir(dir, kTruthPosesFile));
  landmarks_ = open_out(in_dir(dir, kTruthLandmarksFile));
  poses_ << kTruthPosesHeader << "\n";
  landmarks_ << kTruthLandmarksHeader << "\n";
  if (options.preview) {
    const std::string path = in_dir(dir, kPreviewFile);
    preview_ = std::make_unique<cv::VideoWriter>(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), meta.fps,
                                                 cv::Size(camera.width, camera.height));
    if (!preview_->isOpened()) throw UserError(path + ": cannot open an MJPG video for writing");
  }
  if (options.pngs) fs::create_directories(in_dir(dir, "png"));
}

SequenceWriter::~SequenceWriter() = default;

void SequenceWriter::write(const Frame& frame, const TruthPose& pose, const std::vector<TruthLandmark>& landmarks) {
  if (frame.uyvy.type() != CV_8UC2 || frame.width() != meta_.width || frame.height() != meta_.height)
    throw std::logic_error("SequenceWriter::write: frame is not a " + std::to_string(meta_.width) + "x" +
                           std::to_string(meta_.height) + " UYVY frame");
  const cv::Mat packed = frame.uyvy.isContinuous() ? frame.uyvy : frame.uyvy.clone();
  frames_.write(reinterpret_cast<const char*>(packed.data), static_cast<std::streamsize>(packed.total() * 2));
  poses_ << truth_pose_csv_row(pose) << "\n";
  for (const auto& l : landmarks) landmarks_ << truth_landmark_csv_row(l, map_) << "\n";
  if (!frames_ || !poses_ || !landmarks_) throw UserError(dir_ + ": write failed (disk full?)");
  if (preview_ || options_.pngs) {
    const cv::Mat bgr = uyvy_to_bgr(frame.uyvy);
    if (preview_) preview_->write(bgr);
    if (options_.pngs) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%05d.png", frames_written_);
      const std::string path = in_dir(in_dir(dir_, "png"), name);
      if (!cv::imwrite(path, bgr)) throw UserError(path + ": cannot write the PNG");
    }
  }
  ++frames_written_;
}

void SequenceWriter::finish(bool interrupted) {
  if (finished_) return;
  finished_ = true;
  frames_.close();
  poses_.close();
  landmarks_.close();
  if (preview_) preview_->release();
  nlohmann::json j = {{"width", meta_.width},
                      {"height", meta_.height},
                      {"fps", meta_.fps},
                      {"pixel_format", meta_.pixel_format},
                      {"frame_count", frames_written_},
                      {"camera", meta_.camera},
                      {"map", meta_.map},
                      {"scenario", meta_.scenario},
                      {"seed", meta_.seed},
                      {"frames", kFramesFile},
                      {"truth", kTruthPosesFile},
                      {"truth_landmarks", kTruthLandmarksFile},
                      {"status", interrupted ? "interrupted" : "complete"}};
  write_text_file(in_dir(dir_, kMetaFile), j.dump(2) + "\n");
}

}  // namespace omninav
