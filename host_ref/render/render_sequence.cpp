#include "host_ref/render/render_sequence.hpp"

#include "host_ref/common/interruption.hpp"
#include "host_ref/common/user_error.hpp"
#include "host_ref/render/pal_video_chain.hpp"
#include "host_ref/render/scenario_file.hpp"
#include "host_ref/render/scene_renderer.hpp"
#include "host_ref/sequence/sequence_folder.hpp"

#include <chrono>

namespace omninav::render {

RenderSummary render_sequence(Scenario scenario, const std::string& out_dir, const RenderOptions& options) {
  if (options.seed) scenario.seed = *options.seed;
  if (options.frames) {
    if (*options.frames < 1) throw UserError("--frames must be >= 1");
    scenario.frames = *options.frames;
  }
  scenario.validate(scenario.name);
  const auto start = std::chrono::steady_clock::now();

  SceneRenderer renderer(scenario, scenario.seed);
  SequenceMeta meta;
  meta.fps = scenario.fps;
  meta.scenario = scenario_to_json(scenario);
  meta.seed = scenario.seed;
  SequenceWriterOptions writer_options;
  writer_options.preview = options.preview;
  writer_options.pngs = options.pngs;
  writer_options.force = options.force;
  const InterruptionScope interruption;  // SIGINT/SIGTERM: stop at the next frame boundary
  // camera.yaml states the nominal camera where the scenario has one (the truth stays in meta.json).
  // It also states the video chain's chroma delay (pal_video_chain.hpp), a fixed property of the
  // camera and decoder that a site measures once, as it measures the lens.
  EquidistantParams stated = scenario.nominal_camera.value_or(scenario.camera);
  stated.chroma_delay_px = scenario.realism.chroma_delay_ns * 1e-3 * kBt601LumaRateMhz;
  SequenceWriter writer(out_dir, meta, stated, scenario.map(), writer_options);
  for (int i = 0; i < scenario.frames && !interrupt_requested(); ++i) {
    const RenderedFrame rendered = renderer.render(i);
    writer.write(rendered.frame, rendered.pose, rendered.landmarks);
  }
  writer.finish(interrupt_requested());

  RenderSummary summary;
  summary.interrupted = interrupt_requested();
  summary.frames = writer.frames_written();
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace omninav::render
