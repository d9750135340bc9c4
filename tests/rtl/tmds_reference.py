#!/usr/bin/env python3
"""TMDS reference encoder written from the DVI 1.0 specification (section 3.2.2, the encoding
flow chart), independent of tb/tmds.h and the RTL. Prints, for every byte and every running
disparity the encoder can reach (found here by a closure from 0), one line
    data CNT BYTE WORD CNT_AFTER
then one line per control token
    ctrl C1C0 WORD
and the reachable disparities
    reachable D0 D1 ...
Numbers are decimal; WORD bit 0 is the first bit sent. Used by tests/rtl/test_tmds.cpp."""


def ones(bits):
    return sum(bits)


def encode(d, cnt):
    D = [(d >> i) & 1 for i in range(8)]
    # Stage 1: XOR or XNOR chain, whichever gives fewer transitions.
    if ones(D) > 4 or (ones(D) == 4 and D[0] == 0):
        q_m = [D[0]]
        for i in range(1, 8):
            q_m.append(1 - (q_m[i - 1] ^ D[i]))
        q_m.append(0)
    else:
        q_m = [D[0]]
        for i in range(1, 8):
            q_m.append(q_m[i - 1] ^ D[i])
        q_m.append(1)
    n1 = ones(q_m[:8])
    n0 = 8 - n1
    inv = [1 - b for b in q_m[:8]]
    # Stage 2: DC balance.
    if cnt == 0 or n1 == n0:
        q_out = (q_m[:8] if q_m[8] else inv) + [q_m[8], 1 - q_m[8]]
        cnt = cnt + (n1 - n0) if q_m[8] else cnt + (n0 - n1)
    elif (cnt > 0 and n1 > n0) or (cnt < 0 and n0 > n1):
        q_out = inv + [q_m[8], 1]
        cnt = cnt + 2 * q_m[8] + (n0 - n1)
    else:
        q_out = q_m[:8] + [q_m[8], 0]
        cnt = cnt - 2 * (1 - q_m[8]) + (n1 - n0)
    return sum(b << i for i, b in enumerate(q_out)), cnt


# Control tokens as the specification writes them, q_out[0:9] (first bit sent first).
CTRL = {0b00: "0010101011", 0b01: "1101010100", 0b10: "0010101010", 0b11: "1101010101"}


def main():
    reach, todo = {0}, [0]
    while todo:
        c = todo.pop()
        for d in range(256):
            _, c2 = encode(d, c)
            if c2 not in reach:
                reach.add(c2)
                todo.append(c2)
    for c in sorted(reach):
        for d in range(256):
            q, c2 = encode(d, c)
            print("data", c, d, q, c2)
    for c, s in sorted(CTRL.items()):
        print("ctrl", c, sum(int(b) << i for i, b in enumerate(s)))
    print("reachable", *sorted(reach))


if __name__ == "__main__":
    main()
