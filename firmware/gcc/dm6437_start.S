/* Reset entry of the tic6x-elf-gcc firmware image (firmware/gcc/dm6437.ld): what TI's rts64plus
 * boot (_c_int00) does for the cl6x build, for the GNU toolchain. C6000 EABI register roles: B15 is
 * the stack pointer (8-byte aligned, pointing at the first free word below the stack's top), B14 the
 * data page pointer that near data is addressed from (__c6xabi_DSBT_BASE). Then .bss and .far are
 * zeroed (the C rule for objects without an initializer; the loader placed .neardata / .fardata) and
 * main runs; main never returns (hal/dm6437/main.c), a return would spin here. */
	.section .text.dm6437_start, "ax", @progbits
	.global _c_int00
_c_int00:
	mvkl	.s2	__stack_top - 8, B15
	mvkh	.s2	__stack_top - 8, B15
	mvkl	.s2	__c6xabi_DSBT_BASE, B14
	mvkh	.s2	__c6xabi_DSBT_BASE, B14

	/* zero [__bss_start, __bss_end) and [__far_start, __far_end), 8 bytes a store (both 8-aligned) */
	mvkl	.s1	__bss_start, A4
	mvkh	.s1	__bss_start, A4
	mvkl	.s1	__bss_end, A5
	mvkh	.s1	__bss_end, A5
	mvkl	.s1	__far_start, A6
	mvkh	.s1	__far_start, A6
	mvkl	.s1	__far_end, A7
	mvkh	.s1	__far_end, A7
	zero	.l1	A2
	zero	.l1	A3
	call	.s2	zero_range
	mvkl	.s2	1f, B3
	mvkh	.s2	1f, B3
	nop	3
1:	mv	.l1	A6, A4
	mv	.l1	A7, A5
	call	.s2	zero_range
	mvkl	.s2	2f, B3
	mvkh	.s2	2f, B3
	nop	3
2:	call	.s2	main
	mvkl	.s2	3f, B3
	mvkh	.s2	3f, B3
	nop	3
3:	b	.s2	3b
	nop	5

/* zero_range: stores A3:A2 (zero) at A4, A4 + 8, ... while A4 < A5; returns through B3. */
zero_range:
	cmpltu	.l1	A4, A5, A1
  [!A1]	b	.s2	B3
	nop	5
	stdw	.d1t1	A3:A2, *A4++
	b	.s1	zero_range
	nop	5
