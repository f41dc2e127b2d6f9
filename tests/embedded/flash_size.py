#!/usr/bin/env python3
"""Flash size and soft-double use of the marine-core probe (an ELF32 ARM executable).

Prints the sizes of `.text`, `.rodata` and `.ARM.exidx` (bytes) and their sum (the flash the
code takes), the soft-float double-precision helpers linked in (`__aeabi_d*`, `__aeabi_*2d`,
`__*df*`), and, when `llvm-objdump` is on PATH, every call to one of them from outside the
`libm` crate, grouped by calling function.

Exit status 1 when the flash exceeds --budget, or when code outside `libm` calls a
soft-double helper other than `__aeabi_f2d` (f32 -> f64, the conversion of an error payload
such as `Error::OutOfRange { value: f64 }`, which runs only on the error path). Any other helper
(`__aeabi_dadd`, `__aeabi_d2f`, ...) means f64 arithmetic or an f64 constant converted at run
time in the f32 path. No third-party modules: the ELF is parsed here.
"""

import argparse
import re
import shutil
import struct
import subprocess
import sys
from collections import Counter

SOFT_DOUBLE = re.compile(r"^(__aeabi_d[a-z0-9]+|__aeabi_[a-z0-9]+2d|__[a-z]+df[0-9]+)$")
FLASH_SECTIONS = (".text", ".rodata", ".ARM.exidx")


def read_elf(path):
    """(sections {name: size}, symbol names) of a little-endian ELF32 file."""
    data = open(path, "rb").read()
    if data[:4] != b"\x7fELF" or data[4] != 1 or data[5] != 1:
        sys.exit(f"{path}: not a little-endian ELF32 file")
    shoff, = struct.unpack_from("<I", data, 0x20)
    shentsize, shnum, shstrndx = struct.unpack_from("<HHH", data, 0x2E)
    headers = [struct.unpack_from("<IIIIIIIIII", data, shoff + i * shentsize) for i in range(shnum)]
    strtab_off = headers[shstrndx][4]

    def name_at(table_off, off):
        end = data.index(b"\0", table_off + off)
        return data[table_off + off:end].decode()

    sections, symbols = {}, set()
    for h in headers:
        name = name_at(strtab_off, h[0])
        sections[name] = sections.get(name, 0) + h[5]
        if h[1] == 2:  # SHT_SYMTAB
            link_off = headers[h[6]][4]
            for k in range(h[5] // 16):
                st_name = struct.unpack_from("<I", data, h[4] + 16 * k)[0]
                if st_name:
                    symbols.add(name_at(link_off, st_name))
    return sections, symbols


def soft_double_calls(path):
    """Counter of (calling function, helper) for calls from outside libm, or None."""
    objdump = shutil.which("llvm-objdump")
    if objdump is None:
        return None
    asm = subprocess.run(
        [objdump, "-d", "--no-show-raw-insn", path], check=True, capture_output=True, text=True
    ).stdout
    calls, fn = Counter(), None
    for line in asm.splitlines():
        m = re.match(r"^[0-9a-f]+ <(.*)>:$", line)
        if m:
            if not m.group(1).startswith("$"):
                fn = m.group(1)
            continue
        m = re.search(r"\tb(?:l|\.w)?\s+0x[0-9a-f]+ <([^>+]+)>", line)
        if m and SOFT_DOUBLE.match(m.group(1)) and fn and not SOFT_DOUBLE.match(fn):
            if "libm" not in fn and "compiler_builtins" not in fn:
                calls[(fn, m.group(1))] += 1
    return calls


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("elf")
    ap.add_argument("--budget", type=int, default=0, help="maximum flash in bytes (0: none)")
    args = ap.parse_args()

    sections, symbols = read_elf(args.elf)
    flash = sum(sections.get(s, 0) for s in FLASH_SECTIONS)
    for s in FLASH_SECTIONS:
        print(f"{s:<12} {sections.get(s, 0):>7} B")
    print(f"{'flash':<12} {flash:>7} B" + (f"   (budget {args.budget} B)" if args.budget else ""))
    helpers = sorted(s for s in symbols if SOFT_DOUBLE.match(s))
    print(f"soft-double helpers linked: {len(helpers)}: {' '.join(helpers) or '-'}")

    failed = False
    calls = soft_double_calls(args.elf)
    if calls is None:
        print("SKIPPED soft-double call sites: llvm-objdump not found")
    else:
        print(f"soft-double call sites outside libm: {sum(calls.values())}")
        for (fn, helper), n in sorted(calls.items()):
            print(f"  {n:>3} x {helper:<14} in {fn}")
            if helper != "__aeabi_f2d":
                failed = True
                print(f"FAIL: {helper} outside libm: f64 work in the f32 path")
    if args.budget and flash > args.budget:
        failed = True
        print(f"FAIL: flash {flash} B exceeds the budget of {args.budget} B")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
