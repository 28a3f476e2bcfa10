#include "firmware/hal/host/hal_host.h"

#include "firmware/app/fw_limits.h"
#include "firmware/hal/soft/edma_soft.h"

#include <string.h>
#include <time.h>

/* Two capture buffers in "DDR2": the firmware reads one while the source fills the other. */
#define HOST_FRAME_PITCH (FW_FRAME_MAX_W * 2)
static uint8_t host_frames[2][FW_FRAME_MAX_BYTES];
static unsigned host_next_buffer;
static hal_host_video_source host_video;
static hal_host_uart_sink host_uart;
static hal_host_counters host_counters;

void hal_host_configure(const hal_host_video_source *video, const hal_host_uart_sink *uart) {
  memset(&host_video, 0, sizeof host_video);
  memset(&host_uart, 0, sizeof host_uart);
  if (video) host_video = *video;
  if (uart) host_uart = *uart;
  memset(&host_counters, 0, sizeof host_counters);
  host_next_buffer = 0;
}

const hal_host_counters *hal_host_get_counters(void) { return &host_counters; }

int hal_video_wait_frame(hal_frame *frame) {
  uint8_t *buffer;
  uint16_t width = 0, height = 0;
  uint32_t index = 0, time_ms = 0;
  if (!host_video.next_frame) return 0;
  buffer = host_frames[host_next_buffer];
  if (!host_video.next_frame(host_video.context, buffer, HOST_FRAME_PITCH, &width, &height, &index,
                             &time_ms))
    return 0;
  if (width > FW_FRAME_MAX_W || height > FW_FRAME_MAX_H) return 0;
  host_next_buffer ^= 1u;
  frame->uyvy = buffer;
  frame->pitch_bytes = HOST_FRAME_PITCH;
  frame->width = width;
  frame->height = height;
  frame->index = index;
  frame->time_ms = time_ms;
  ++host_counters.frames;
  return 1;
}

void hal_video_release_frame(const hal_frame *frame) { (void)frame; }

void hal_edma_copy_2d(unsigned channel, const hal_edma_transfer *transfer) {
  (void)channel; /* the copy is done at once, so every channel is complete when this returns */
  edma_soft_execute(transfer);
  ++host_counters.edma_transfers;
  host_counters.edma_bytes += edma_soft_bytes(transfer);
}

void hal_edma_wait(unsigned channel) { (void)channel; }

/* The page store in "DDR2" (hal.h); 8-byte aligned as the chip's section. */
static double host_page_store[FW_PAGE_STORE_BYTES / sizeof(double)];
void *hal_page_store(void) { return host_page_store; }

void hal_uart_write(const uint8_t *bytes, size_t count) {
  host_counters.uart_bytes += count;
  if (host_uart.write) host_uart.write(host_uart.context, bytes, count);
}

uint32_t hal_cycles(void) {
  /* clock() is C89; scaled to 600 MHz cycles so the units match the chip's TSCL, which wraps
   * at 32 bits (through uint64_t, since a double beyond 2^32 cannot convert to uint32_t). */
  return (uint32_t)(uint64_t)((double)clock() * (600e6 / (double)CLOCKS_PER_SEC));
}

void hal_cache_writeback(const void *address, size_t bytes) {
  (void)address; /* host memory is coherent */
  (void)bytes;
}

void hal_cache_invalidate(const void *address, size_t bytes) {
  (void)address;
  (void)bytes;
}

void hal_work_done(hal_work kind, uint32_t items, uint32_t size) {
  (void)size;
  if ((unsigned)kind >= HAL_WORK_KINDS) return;
  ++host_counters.work_calls[kind];
  host_counters.work_items[kind] += items;
}
