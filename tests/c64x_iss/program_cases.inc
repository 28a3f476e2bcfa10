// Small programs for the pipeline (delay slots, NOP n cut short by a branch, parallel reads
// before writes), as GNU as assembles them (scripts/c64x_iss/assemble_cases.py fills the words).
// Each runs from address 0 to the end of its words; see program_test.cpp for the expected state.
// clang-format off
PROGRAM(branch_five_delay_slots,
        "mvk .s1 0, a3; b .s1 L1; add .l1 1, a3, a3; add .l1 1, a3, a3; add .l1 1, a3, a3; "
        "add .l1 1, a3, a3; add .l1 1, a3, a3; add .l1 1, a3, a3; add .l1 1, a3, a3; "
        "L1: mvk .s1 100, a4",
        {0x01800028, 0x00000490, 0x018C2058, 0x018C2058, 0x018C2058, 0x018C2058, 0x018C2058, 0x018C2058, 0x018C2058, 0x02003228})
PROGRAM(nop_cut_short_by_branch,
        "mvk .s1 0, a3; b .s1 L1; nop 9; add .l1 1, a3, a3; L1: mvk .s1 1, a4",
        {0x01800028, 0x00000210, 0x00010000, 0x018C2058, 0x020000A8})
PROGRAM(bnop_fills_delay_slots,
        "bnop .s1 L1, 5; add .l1 1, a3, a3; add .l1 1, a3, a3; L1: mvk .s1 2, a4",
        {0x0003A120, 0x018C2058, 0x018C2058, 0x02000128})
PROGRAM(predicated_branch_not_taken,
        "mvk .s1 0, a1; [a1] b .s1 L1; nop 5; mvk .s1 3, a4; L1: mvk .s1 4, a5",
        {0x00800028, 0x80000210, 0x00008000, 0x020001A8, 0x02800228})
PROGRAM(parallel_reads_before_writes,
        "add .l1 0, a1, a3 || add .s1 0, a3, a1",
        {0x01840059, 0x008C01A0})
PROGRAM(load_lands_after_four_delay_slots,
        "ldw .d1t1 *a8, a3; nop 1; nop 1; nop 1; nop 1; mvk .s1 1, a4",
        {0x01A00264, 0x00000000, 0x00000000, 0x00000000, 0x00000000, 0x020000A8})
PROGRAM(multiply_lands_after_one_delay_slot,
        "mpy .m1x a1, b1, a3; nop 1; mvk .s1 1, a4",
        {0x01843C80, 0x00000000, 0x020000A8})
PROGRAM(dotp2_lands_after_three_delay_slots,
        "dotp2 .m1x a1, b1, a3; nop 1; nop 1; nop 1; mvk .s1 1, a4",
        {0x01843330, 0x00000000, 0x00000000, 0x00000000, 0x020000A8})
PROGRAM(register_branch_and_return_address,
        "addkpc .s2 L1, b5, 0; b .s2 b5; addkpc .s2 L2, b3, 4; L2: mvk .s1 9, a4; L1: mvk .s1 7, a5",
        {0x02840162, 0x00140362, 0x01838162, 0x020004A8, 0x028003A8})
PROGRAM(tscl_counts_cycles,
        "mvc .s2 tscl, b5; nop 3; mvc .s2 tscl, b6",
        {0x02A803E2, 0x00004000, 0x032803E2})
PROGRAM(bdec_loop,
        "mvk .s1 0, a3; mvk .s2 3, b0; L1: bdec .s2 L1, b0; add .l1 1, a3, a3; nop 4; mvk .s1 5, a4",
        {0x01800028, 0x000001AA, 0x00005022, 0x018C2058, 0x00006000, 0x020002A8})
// The speed benchmark's loop (c64x_iss/bench): eight instructions in parallel, then NOP 5.
PROGRAM(benchmark_loop,
        "mvk .s2 10000, b0; L1: bdec .s2 L1, b0 || ldw .d1t1 *a8, a3 || add .l1 a1, a1, a5 || "
        "mpy .m1 a1, a1, a6 || add .s1 a1, a4, a7 || add .l2 b1, b1, b5 || add .d2 b1, b4, b7 || "
        "mpy .m2 b1, b1, b6; nop 5",
        {0x0013882A, 0x00003023, 0x01A00265, 0x02842079, 0x03042C81, 0x039021E1, 0x0284207B, 0x03848843, 0x03042C82, 0x00008000})
// Interrupts (interrupt_test.cpp): a main program and the service fetch packets the tests place
// at ISTB + 32 n.
PROGRAM(eight_adds,
        "add .l1 1, a3, a3; add .l1 1, a3, a3; add .l1 1, a3, a3; add .l1 1, a3, a3; "
        "add .l1 1, a3, a3; add .l1 1, a3, a3; add .l1 1, a3, a3; add .l1 1, a3, a3",
        {0x018C2058, 0x018C2058, 0x018C2058, 0x018C2058, 0x018C2058, 0x018C2058, 0x018C2058, 0x018C2058})
PROGRAM(isr_mark_and_return,
        "mvk .s1 7, a9; b .s2 irp; nop 5",
        {0x048003A8, 0x001800E2, 0x00008000})
PROGRAM(nmi_mark_and_return,
        "mvk .s1 7, a9; b .s2 nrp; nop 5",
        {0x048003A8, 0x001C00E2, 0x00008000})
PROGRAM(dint_then_rint,
        "dint; add .l1 1, a3, a3; add .l1 1, a3, a3; rint; add .l1 1, a3, a3; add .l1 1, a3, a3",
        {0x10004000, 0x018C2058, 0x018C2058, 0x10006000, 0x018C2058, 0x018C2058})
PROGRAM(idle_then_mark,
        "idle; mvk .s1 5, a4",
        {0x0001E000, 0x020002A8})
PROGRAM(isr_and_icr_by_mvc,
        "mvc .s2 b1, isr; nop 1; mvc .s2 ifr, b2; mvc .s2 b1, icr; nop 1; mvc .s2 ifr, b3",
        {0x010403A2, 0x00000000, 0x010803E2, 0x018403A2, 0x00000000, 0x018803E2})
// clang-format on
