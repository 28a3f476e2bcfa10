#include "firmware/app/fw_track_pages.h"

#include "firmware/app/fw_limits.h"
#include "firmware/app/fw_platform.h"
#include "firmware/hal/hal.h"

typedef char fw_page_store_holds_every_tracker[(long)FW_MAX_TRACKS * (long)sizeof(fw_fmepf) <= FW_PAGE_STORE_BYTES ? 1 : -1];
typedef char fw_tracker_state_is_one_edma_array[sizeof(fw_fmepf) <= 65535u ? 1 : -1]; /* ACNT is 16 bits */
typedef char fw_resident_trackers_are_trackers[FW_RESIDENT_TRACKS <= FW_MAX_TRACKS ? 1 : -1];

/* The resident trackers' states, in L2 for good (the CPU's only: no EDMA touches them). */
#ifdef __TI_COMPILER_VERSION__
#pragma DATA_SECTION(fw_resident, ".l2data")
#endif
static fw_fmepf fw_resident[FW_RESIDENT_TRACKS];

static fw_fmepf *copies[2];
static unsigned current; /* the copy fw_pages_take returned last for a paged slot */
static unsigned incoming; /* the copy the next paged take returns */
static int busy;          /* a transfer is in flight on FW_PAGE_CHANNEL (hal_edma_wait needs one) */
static uint32_t moved;
static int taken_resident; /* the last take was a resident slot (put and hold have nothing to do) */

static int resident(unsigned slot) { return slot < FW_RESIDENT_TRACKS; }
/* Paged slot k's state in the store (slots below FW_RESIDENT_TRACKS have none there). */
static fw_fmepf *store(unsigned slot) { return (fw_fmepf *)hal_page_store() + (slot - FW_RESIDENT_TRACKS); }

static void idle(void) {
  if (!busy) return;
  hal_edma_wait(FW_PAGE_CHANNEL);
  busy = 0;
}

/* One state, one array: ACNT = sizeof(fw_fmepf), BCNT = CCNT = 1. */
static void start(const fw_fmepf *from, fw_fmepf *to) {
  hal_edma_transfer t;
  idle();
  t.src = from;
  t.dst = to;
  t.acnt = (uint16_t)sizeof(fw_fmepf);
  t.bcnt = 1;
  t.ccnt = 1;
  t.src_bidx = t.dst_bidx = t.src_cidx = t.dst_cidx = 0;
  hal_edma_copy_2d(FW_PAGE_CHANNEL, &t);
  busy = 1;
  moved += (uint32_t)sizeof(fw_fmepf);
}

/* The next paged slot's state on its way into the copy not in use. */
static void prefetch(unsigned slot) {
  incoming = current ^ 1u;
  start(store(slot), copies[incoming]);
}

void fw_pages_init(fw_fmepf *copy0, fw_fmepf *copy1) {
  idle();
  copies[0] = copy0;
  copies[1] = copy1;
  current = incoming = 0;
  moved = 0;
  taken_resident = 0;
}

void fw_pages_begin(int first_paged_slot) {
  if (first_paged_slot != FW_PAGES_NONE) prefetch((unsigned)first_paged_slot);
}

fw_fmepf *fw_pages_take(unsigned slot, int next_paged_slot) {
  taken_resident = resident(slot);
  if (taken_resident) return &fw_resident[slot]; /* a prefetch in flight goes on meanwhile */
  idle(); /* this slot's state is in (and the previous copy's write-back is out) */
  current = incoming;
  if (next_paged_slot != FW_PAGES_NONE) prefetch((unsigned)next_paged_slot);
  return copies[current];
}

void fw_pages_put(unsigned slot) {
  if (!taken_resident) start(copies[current], store(slot));
}

void fw_pages_hold(void) {
  if (!taken_resident) idle();
}

void fw_pages_finish(void) { idle(); }

fw_fmepf *fw_pages_scratch(unsigned slot) {
  taken_resident = resident(slot);
  if (taken_resident) return &fw_resident[slot];
  idle();
  return copies[current];
}

void fw_pages_store(unsigned slot) {
  if (resident(slot)) return;
  start(copies[current], store(slot));
  idle();
}

uint32_t fw_pages_bytes(void) { return moved; }
