; A whole program for the ISS's program runner, linked by c64x_iss/target/iss.ld: it prints
; "hello, argc=N\n" through a CIO write (the _CIOBUF_ / C$$IO$$ protocol of libgloss/tic6x) and
; ends at C$$EXIT with A4 = 7. Rebuild: scripts/c64x_iss/build_test_elf.sh BIN_DIR.
	.text
	.global _start
_start:
	mvkl .s2 _STACK_START, b15
	mvkh .s2 _STACK_START, b15
	addkpc .s2 main, b3, 0
	b .s2 b3
	nop 5
	.global main
main:
	mv .l1 a4, a9                  ; argc, set by the runner at main
	mvkl .s1 _CIOBUF_, a6
	mvkh .s1 _CIOBUF_, a6
	mvk .s1 14, a5                 ; data length
	stw .d1t1 a5, *a6              ; length (word at 0)
	mvk .s1 0xf3, a5
	stb .d1t1 a5, *+a6[4]          ; command: write
	; parameters big endian, as newlib 3.3's libgloss/tic6x sends them (c64x_iss/cio_host.cpp)
	zero .l1 a7
	stb .d1t1 a7, *+a6[5]          ; fd high byte
	mvk .s1 1, a5
	stb .d1t1 a5, *+a6[6]          ; fd = 1 (low byte)
	stb .d1t1 a7, *+a6[7]          ; length high byte
	mvk .s1 14, a5
	stb .d1t1 a5, *+a6[8]          ; length low byte
	addaw .d1 a6, 3, a8            ; data at byte 13: write "hello, argc=N\n" byte by byte
	add .l1 1, a8, a8
	mvkl .s2 message, b4
	mvkh .s2 message, b4
	mvk .s2 13, b0
copy:
	ldbu .d2t2 *b4++, b5
	nop 4
	mv .l1x b5, a5
	stb .d1t1 a5, *a8++
	[b0] sub .s2 b0, 1, b0
	[b0] b .s1 copy
	nop 5
	add .l1 15, a9, a5             ; '0' + argc = 15 + 33 + argc (s5 constants reach 15)
	addk .s1 33, a5
	stb .d1t1 a5, *-a8[1]          ; overwrite the placeholder digit
	mvk .s1 10, a5
	stb .d1t1 a5, *a8
	.global C$$IO$$
	nop
C$$IO$$:
	nop
	mvk .s1 7, a4
	.global C$$EXIT
C$$EXIT:
	nop
	idle

	.data
message:
	.string "hello, argc=?"
	.bss
	.global _CIOBUF_
	.align 8
_CIOBUF_:
	.space 64
