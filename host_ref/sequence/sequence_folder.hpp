// A rendered sequence folder (docs/file_formats.md):
//   meta.json            {width, height, fps, pixel_format: "UYVY", frame_count, camera: "camera.yaml",
//                         map: "map.yaml", scenario: {name, ...parameters}, seed, generator}
//   camera.yaml, map.yaml  the camera and landmark map the frames were rendered with
//   frames.uyvy          raw UYVY frames back to back (width * height * 2 bytes each), streamed
//   truth.csv, truth_landmarks.csv  (truth_files.hpp)
//   preview.avi          optional MJPG preview (BGR), png/frame_NNNNN.png optional stills
#pragma once

#include "algo/camera/equidistant_fisheye.hpp"
#include "algo/common/frame.hpp"
#include "algo/map/landmark_map.hpp"
#include "host_ref/sequence/truth_files.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace cv {
class VideoWriter;
}

namespace omninav {

inline constexpr const char* kMetaFile = "meta.json";
inline constexpr const char* kFramesFile = "frames.uyvy";
inline constexpr const char* kCameraFile = "camera.yaml";
inline constexpr const char* kMapFile = "map.yaml";
inline constexpr const char* kPreviewFile = "preview.avi";

struct SequenceMeta {
  int width = 0;
  int height = 0;
  double fps = 25.0;
  std::string pixel_format = "UYVY";
  int frame_count = 0;
  std::string camera = kCameraFile;  // relative to the folder
  std::string map = kMapFile;
  nlohmann::json scenario = nlohmann::json::object();  // {"name": ..., parameters}
  unsigned long long seed = 0;
};

// Reads and checks <dir>/meta.json (UserError naming the file and field).
SequenceMeta read_sequence_meta(const std::string& dir);
std::string sequence_camera_path(const std::string& dir, const SequenceMeta& meta);
std::string sequence_map_path(const std::string& dir, const SequenceMeta& meta);

// The camera and map files a command reads for its --input (docs/cli.md): the ones given, else a
// rendered folder's own. UserError, one line, when the input does not exist (a glob of image files
// excepted), when it is an unfinished render (frames.uyvy without meta.json), or when a file is
// needed and neither given nor in a rendered folder. `map_needed` false: the map may stay empty.
struct InputFiles {
  std::string camera, map;
};
InputFiles input_camera_and_map(const std::string& input, const std::string& camera, const std::string& map,
                                bool map_needed = true);

// What a rendered sequence is, in one line a run records (summary.json "input_identity") and eval
// compares with the truth it is given: scenario name, seed, frame count and a digest (FNV-1a 64 of
// the resolved scenario's JSON), e.g. "paper_path (seed 1, 485 frames, scenario 3f2a...)".
std::string sequence_identity(const SequenceMeta& meta);

struct SequenceWriterOptions {
  bool preview = false;   // preview.avi (MJPG)
  bool pngs = false;      // png/frame_NNNNN.png
  bool force = false;     // allow writing into an existing non-empty folder
};

// Streams a sequence to a folder: every frame goes to disk as it is written, so memory does not
// grow with the sequence length. meta.json is written by finish() (frame_count known then).
class SequenceWriter {
 public:
  // Creates the folder (refusing an existing non-empty one unless options.force) and writes
  // camera.yaml and map.yaml.
  SequenceWriter(const std::string& dir, const SequenceMeta& meta, const EquidistantParams& camera,
                 const LandmarkMap& map, const SequenceWriterOptions& options);
  ~SequenceWriter();
  SequenceWriter(const SequenceWriter&) = delete;
  SequenceWriter& operator=(const SequenceWriter&) = delete;

  void write(const Frame& frame, const TruthPose& pose, const std::vector<TruthLandmark>& landmarks);
  // Writes meta.json last, so a folder with meta.json is a finished sequence; `interrupted` says the
  // render stopped early (meta.json "status": "interrupted", frame_count the frames written).
  void finish(bool interrupted = false);
  int frames_written() const { return frames_written_; }

 private:
  std::string dir_;
  SequenceMeta meta_;
  LandmarkMap map_;  // names the truth rows' landmarks
  SequenceWriterOptions options_;
  std::ofstream frames_, poses_, landmarks_;
  std::unique_ptr<cv::VideoWriter> preview_;
  int frames_written_ = 0;
  bool finished_ = false;
};

}  // namespace omninav
