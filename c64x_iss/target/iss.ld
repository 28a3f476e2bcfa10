/* GNU ld script of programs that run on the ISS (c64x_iss/program_run.hpp): a newlib/libgloss
 * program for the C64x+ (crt0 of libgloss/tic6x: stack at _STACK_START, B14 = __c6xabi_DSBT_BASE,
 * heap between _HEAP_START and _HEAP_MAX, C I/O through _CIOBUF_ in .cio). Everything lives in the
 * DM6437's DDR2 window (SPRS345: 0x80000000): the ISS models no caches, so placement costs nothing
 * and the 64 MB the ISS maps leave room for a heap that holds whole frames. The top 4 KB of DDR2
 * are the ISS's argv page. Near data (.neardata, .rodata, .bss) comes first after B14 so that every
 * object GCC addresses from B14 (15-bit scaled offsets) is within reach.
 */
OUTPUT_FORMAT("elf32-tic6x-le")
ENTRY(_start)

MEMORY
{
  DDR2 (rwx) : ORIGIN = 0x80000000, LENGTH = 0x03FFF000
}

SECTIONS
{
  .text : ALIGN(32) { *(.text.startup .text.startup.*) *(.text .text.*) } > DDR2
  .init : { KEEP(*(SORT_NONE(.init))) } > DDR2
  .fini : { KEEP(*(SORT_NONE(.fini))) } > DDR2
  .const : ALIGN(8) { *(.const .const.*) *(.switch .switch.*) } > DDR2
  .c6xabi.extab : { *(.c6xabi.extab*) } > DDR2
  .c6xabi.exidx : { PROVIDE_HIDDEN(__exidx_start = .); *(.c6xabi.exidx*) PROVIDE_HIDDEN(__exidx_end = .); } > DDR2
  .init_array : { PROVIDE_HIDDEN(__init_array_start = .); KEEP(*(SORT(.init_array.*))) KEEP(*(.init_array)) PROVIDE_HIDDEN(__init_array_end = .); } > DDR2
  .fini_array : { PROVIDE_HIDDEN(__fini_array_start = .); KEEP(*(SORT(.fini_array.*))) KEEP(*(.fini_array)) PROVIDE_HIDDEN(__fini_array_end = .); } > DDR2
  .ctors : { KEEP(*crtbegin*.o(.ctors)) KEEP(*(EXCLUDE_FILE(*crtend*.o) .ctors)) KEEP(*(SORT(.ctors.*))) KEEP(*(.ctors)) } > DDR2
  .dtors : { KEEP(*crtbegin*.o(.dtors)) KEEP(*(EXCLUDE_FILE(*crtend*.o) .dtors)) KEEP(*(SORT(.dtors.*))) KEEP(*(.dtors)) } > DDR2
  .got : { *(.got.plt) *(.igot.plt) *(.got) *(.igot) } > DDR2
  .dsbt : { *(.dsbt) } > DDR2

  .neardata : ALIGN(8) { PROVIDE_HIDDEN(__c6xabi_DSBT_BASE = .); *(.neardata .neardata.*) *(.gnu.linkonce.s.*) } > DDR2
  .rodata : ALIGN(8) { *(.rodata .rodata.*) } > DDR2
  .bss : ALIGN(8) { __bss_start = .; *(.bss .bss.*) *(COMMON) . = ALIGN(8); __bss_end = .; } > DDR2
  .fardata : ALIGN(8) { *(.fardata .fardata.*) *(.data .data.*) } > DDR2
  .far : ALIGN(8) { *(.far .far.*) } > DDR2
  .cio : ALIGN(8) { *(.cio) } > DDR2

  .heap : ALIGN(8) { _HEAP_START = .; . += 0x02000000; _HEAP_MAX = .; } > DDR2
  .stack : ALIGN(8) { . += 0x00100000; _STACK_START = .; } > DDR2

  .c6xabi.attributes 0 : { KEEP(*(.c6xabi.attributes)) KEEP(*(.gnu.attributes)) }
}
