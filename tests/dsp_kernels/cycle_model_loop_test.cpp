// The software-pipelined loop model against schedules worked out by hand from SPRU732's unit
// counts and latencies, and the TI calibration within 10% of the published figures.
#include "dsp_kernels/cycle_model/c64x_kernel_plan.h"
#include "dsp_kernels/cycle_model/calibration.h"
#include "dsp_kernels/cycle_model/fmepf_plans.h"
#include "dsp_kernels/cycle_model/kernel_catalog.h"
#include "dsp_kernels/cycle_model/recognition_plans.h"
#include "dsp_kernels/cycle_model/ti_kernels.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

namespace {

TEST(C64xOpLatency, FollowsTheDelaySlotsOfFactsMd) {
  EXPECT_EQ(c64x_op_latency("LDBU"), 5u);
  EXPECT_EQ(c64x_op_latency("LDNDW"), 5u);
  EXPECT_EQ(c64x_op_latency("_amem8"), 5u);
  EXPECT_EQ(c64x_op_latency("_dotpu4"), 4u);
  EXPECT_EQ(c64x_op_latency("_mpy2ll"), 4u);
  EXPECT_EQ(c64x_op_latency("_mpyu4ll"), 4u);
  EXPECT_EQ(c64x_op_latency("_mpy32"), 4u);
  EXPECT_EQ(c64x_op_latency("_mpyhl"), 2u);
  EXPECT_EQ(c64x_op_latency("MPY"), 2u);
  EXPECT_EQ(c64x_op_latency("_avgu4"), 2u);
  EXPECT_EQ(c64x_op_latency("B"), 6u);
  EXPECT_EQ(c64x_op_latency("_subabs4"), 1u);
  EXPECT_EQ(c64x_op_latency("ADD"), 1u);
  EXPECT_EQ(c64x_op_latency("_extu"), 1u);
}

// Six .D operations need 3 cycles on two .D units; five M ops need 3 on two .M units.
TEST(C64xLoopModel, ResourceBoundIsTheBusiestUnitUnion) {
  const c64x_op ops[] = {{"LDW", C64X_UNITS_D, 6}, {"MPY", C64X_UNITS_M, 5}, {"ADD", C64X_UNITS_LSD, 1}};
  const char* const path[] = {"LDW", "MPY", "ADD"};
  const c64x_loop_table loop = {"t", ops, 3, 0, nullptr, 0, 0, path, 3, 1};
  const c64x_loop_schedule s = c64x_schedule_loop(&loop);
  EXPECT_EQ(s.resource_bound, 3u);
  EXPECT_DOUBLE_EQ(s.resource_bound_exact, 3.0);
  EXPECT_EQ(s.ii, 3u);
  EXPECT_EQ(s.iteration_latency, 5u + 2u + 1u);
  EXPECT_EQ(s.stages, 3u);  // ceil(8 / 3)
  EXPECT_EQ(c64x_loop_cycles(&s, 10), (10u + 2u) * 3u);
  EXPECT_EQ(c64x_loop_cycles(&s, 0), 0u);
}

// Flexible operations spill into the union: 4 .L-only + 6 .L/.S/.D adds = 10 on 6 units -> 2;
// 9 .L/.S ops alone need ceil(9/4) = 3.
TEST(C64xLoopModel, FlexibleOperationsShareTheUnionOfTheirUnits) {
  const c64x_op a[] = {{"_subabs4", C64X_UNITS_L, 4}, {"ADD", C64X_UNITS_LSD, 6}};
  const c64x_loop_table la = {"a", a, 2, 0, nullptr, 0, 0, nullptr, 0, 1};
  EXPECT_EQ(c64x_schedule_loop(&la).resource_bound, 2u);
  const c64x_op b[] = {{"_pack2", C64X_UNITS_LS, 9}};
  const c64x_loop_table lb = {"b", b, 1, 0, nullptr, 0, 0, nullptr, 0, 1};
  EXPECT_EQ(c64x_schedule_loop(&lb).resource_bound, 3u);
  EXPECT_DOUBLE_EQ(c64x_schedule_loop(&lb).resource_bound_exact, 2.25);
  const c64x_op c[] = {{"ADD", C64X_UNITS_LSD, 1}};
  const c64x_loop_table lc = {"c", c, 1, 5, nullptr, 0, 0, nullptr, 0, 1};  // 5 cross paths on 2
  EXPECT_EQ(c64x_schedule_loop(&lc).resource_bound, 3u);
}

// A multiply-accumulate carried through MPY32 (4) + ADD (1) every iteration cannot start an
// iteration more often than every 5 cycles; spread over 2 accumulators, every 3.
TEST(C64xLoopModel, RecurrenceBoundsTheInitiationInterval) {
  const c64x_op ops[] = {{"_mpy32", C64X_UNITS_M, 1}, {"ADD", C64X_UNITS_LSD, 1}};
  const char* const rec[] = {"_mpy32", "ADD"};
  c64x_loop_table loop = {"r", ops, 2, 0, rec, 2, 1, rec, 2, 1};
  EXPECT_EQ(c64x_schedule_loop(&loop).recurrence_bound, 5u);
  EXPECT_EQ(c64x_schedule_loop(&loop).ii, 5u);
  loop.recurrence_distance = 2;
  EXPECT_EQ(c64x_schedule_loop(&loop).ii, 3u);
}

TEST(C64xLoopModel, ScalarLoopRunsAtItsCriticalPath) {
  const c64x_op ops[] = {{"LDH", C64X_UNITS_D, 1}, {"ADD", C64X_UNITS_LSD, 1}};
  const char* const path[] = {"LDH", "ADD"};
  const c64x_loop_table loop = {"s", ops, 2, 0, nullptr, 0, 0, path, 2, 0};
  const c64x_loop_schedule s = c64x_schedule_loop(&loop);
  EXPECT_EQ(s.ii, 6u);
  EXPECT_EQ(c64x_loop_cycles(&s, 4), 24u);
}

TEST(C64xKernelPlan, AddsCallSetupAndLoopsAndCountsOperations) {
  const c64x_op ops[] = {{"_dotpu4", C64X_UNITS_M, 2}, {"LDW", C64X_UNITS_D, 2}};
  const char* const path[] = {"LDW", "_dotpu4"};
  const c64x_loop_table loop = {"k", ops, 2, 0, nullptr, 0, 0, path, 2, 1};
  c64x_kernel_plan plan;
  c64x_plan_init(&plan, "k", "", 3);
  c64x_plan_add(&plan, &loop, 10, 4);  // ii 1, stages 9
  const c64x_kernel_cycles c = c64x_plan_cycles(&plan);
  EXPECT_EQ(c.modelled, C64X_CALL_OVERHEAD_CYCLES + 3u + C64X_LOOP_SETUP_CYCLES + 4u * (10u + 8u));
  EXPECT_DOUBLE_EQ(c.bound, 40.0);
  EXPECT_EQ(c64x_plan_op_count(&plan, "_dotpu4"), 80u);
  EXPECT_EQ(c64x_plan_op_count(&plan, "_dotp2"), 0u);
}

// If-converted operations take their units every iteration but count only when executed; a
// nested kernel's loops and call overhead repeat per call.
TEST(C64xKernelPlan, PredicatedOperationsIssueAlwaysAndCountWhenExecuted) {
  const c64x_op base[] = {{"LDW", C64X_UNITS_D, 2}};
  const c64x_op taken[] = {{"_dotp2", C64X_UNITS_M, 1}, {"STH", C64X_UNITS_D, 2}};
  const char* const rmw[] = {"LDHU", "ADD", "STH"};
  const c64x_loop_table loop = {"b", base, 1, 0, nullptr, 0, 0, nullptr, 0, 1};
  const c64x_loop_table pred = {"p", taken, 2, 0, rmw, 3, 1, nullptr, 0, 1};
  c64x_kernel_plan plan;
  c64x_plan_init(&plan, "k", "", 0);
  c64x_plan_add_predicated(&plan, &loop, &pred, 10, 3, 7);
  const c64x_loop_schedule s = c64x_run_schedule(&plan.runs[0]);
  EXPECT_EQ(s.resource_bound, 2u);    // 4 .D operations
  EXPECT_EQ(s.recurrence_bound, 7u);  // the predicated read-modify-write
  EXPECT_EQ(c64x_plan_op_count(&plan, "_dotp2"), 7u);
  EXPECT_EQ(c64x_plan_op_count(&plan, "LDW"), 60u);
  c64x_kernel_plan outer;
  c64x_plan_init(&outer, "outer", "", 5);
  c64x_plan_append(&outer, &plan, 4);
  EXPECT_EQ(c64x_plan_op_count(&outer, "_dotp2"), 28u);
  EXPECT_EQ(c64x_plan_cycles(&outer).modelled,
            C64X_CALL_OVERHEAD_CYCLES + 5u + 4u * C64X_CALL_OVERHEAD_CYCLES + 4u * C64X_LOOP_SETUP_CYCLES +
                12u * (10u + 1u - 1u) * 7u);
}

// Acceptance (issue 12): each TI figure predicted within 10% of TI's published count, the two
// recurrence-bound IIR loops among them, and no model bound above what TI published (a bound
// above a measured count would be impossible).
TEST(C64xCalibration, EveryTiKernelWithinTenPercentOfPublished) {
  cm_calibration_point points[16];
  const size_t n = cm_calibration_points(points, 16);
  ASSERT_EQ(n, 8u);
  int recurrence_bound = 0;
  for (size_t i = 0; i < n; ++i) {
    SCOPED_TRACE(points[i].name);
    EXPECT_LE(std::fabs(points[i].error_pct), 10.0);
    EXPECT_GE(static_cast<double>(points[i].predicted), points[i].bound);
    EXPECT_LE(points[i].bound, static_cast<double>(points[i].published));
    EXPECT_STRNE(points[i].source, "?");
    if (std::strstr(points[i].name, "IIR") != nullptr) ++recurrence_bound;
  }
  EXPECT_EQ(recurrence_bound, 2);
  // SPRU198's loop-carried paths: resource bound 2 against recurrence 10; 4 once y stays in a register
  const c64x_loop_schedule reload = c64x_schedule_loop(ti_spru198_iir_loop(0));
  EXPECT_EQ(reload.resource_bound, 2u);
  EXPECT_EQ(reload.recurrence_bound, 10u);
  EXPECT_EQ(c64x_schedule_loop(ti_spru198_iir_loop(1)).recurrence_bound, 4u);
  EXPECT_STREQ(points[0].name, "DSP_dotprod N=256");
  EXPECT_EQ(points[0].published, 78u);
}

// Every loop of every plan - our kernels at several frame sizes and model sizes, both roi_match
// forms, the recognizer's class map and box counts, the TI calibration kernels - is scheduled at
// an ii no lower than its resource bound nor its recurrence bound. (A pipelined loop of ii > 14 does not fit the SPLOOP buffer: the compiler
// pipelines it the C64x way, with a branch; propagate_cv's one-stream generator chain, 24 cycles,
// was one.)
void expect_every_loop_at_or_above_its_bounds(const c64x_kernel_plan& plan) {
  ASSERT_GT(plan.n_runs, 0u) << plan.kernel;
  for (unsigned r = 0; r < plan.n_runs; ++r) {
    const c64x_loop_schedule s = c64x_run_schedule(&plan.runs[r]);
    SCOPED_TRACE(std::string(plan.kernel) + ": " + plan.runs[r].loop->name);
    EXPECT_GE(s.ii, s.resource_bound);
    EXPECT_GE(static_cast<double>(s.ii), s.resource_bound_exact);
    EXPECT_GE(s.ii, s.recurrence_bound);
    EXPECT_GE(s.ii, 1u);
  }
}

TEST(C64xLoopBounds, EveryLoopsIiIsAtLeastBothOfItsBounds) {
  for (unsigned window : {8u, 30u}) {
    for (unsigned region : {window, 60u, 62u}) {
      for (unsigned bins_log2 : {3u, 4u, 5u}) {
        const cm_frame_sizes sizes{window, region, bins_log2, 100};
        cm_catalog_entry entries[CM_CATALOG_MAX];
        const size_t n = cm_kernel_catalog(&sizes, entries, CM_CATALOG_MAX);
        ASSERT_GE(n, 4u);
        for (size_t i = 0; i < n; ++i) expect_every_loop_at_or_above_its_bounds(entries[i].plan);
        const size_t m = cm_other_kernel_catalog(&sizes, entries, CM_CATALOG_MAX);
        ASSERT_EQ(m, 4u);
        for (size_t i = 0; i < m; ++i) expect_every_loop_at_or_above_its_bounds(entries[i].plan);
      }
    }
  }
  for (unsigned model_bins : {0u, 1u, 5u, 12u, 16u, 17u, 255u}) {
    for (int x0 : {0, 1}) {
      c64x_kernel_plan plan;
      cm_roi_match_plan(x0, 60, 60, 30, 30, 4, model_bins, cm_roi_match_dense_max_updates(60, 60, 30, 30), &plan);
      expect_every_loop_at_or_above_its_bounds(plan);
    }
  }
  for (unsigned x0 : {0u, 1u}) {
    c64x_kernel_plan plan;
    cm_hist_uv_uyvy_plan(static_cast<int>(x0), 31, 30, 4, &plan);
    expect_every_loop_at_or_above_its_bounds(plan);
  }
  for (int x0 : {0, 1}) {  // the recognizer's kernels: a search region and the whole PAL frame
    c64x_kernel_plan plan;
    cm_class_map_uyvy_plan(x0, 288, 288, &plan);
    expect_every_loop_at_or_above_its_bounds(plan);
    cm_class_map_uyvy_plan(x0, 719, 576, &plan);
    expect_every_loop_at_or_above_its_bounds(plan);
    cm_box_counts_rows_plan(static_cast<unsigned>(719 + x0), 576, &plan);
    expect_every_loop_at_or_above_its_bounds(plan);
  }
  c64x_kernel_plan plan;
  ti_dsp_dotprod_plan(256, &plan);
  expect_every_loop_at_or_above_its_bounds(plan);
  ti_img_mad_16x16_plan(8, 8, &plan);
  expect_every_loop_at_or_above_its_bounds(plan);
  ti_img_histogram_plan(1024, &plan);
  expect_every_loop_at_or_above_its_bounds(plan);
  for (int y_in_register : {0, 1}) {
    c64x_plan_init(&plan, "SPRU198 IIR", "", 0);
    c64x_plan_add(&plan, ti_spru198_iir_loop(y_in_register), 100, 1);
    expect_every_loop_at_or_above_its_bounds(plan);
  }
}

}  // namespace
