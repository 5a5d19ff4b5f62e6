"""Turn exi_protocol/golden/vectors.json into a C++ header of byte arrays for the on-target EXI
tests (the target cannot read JSON). Usage: exi_golden_header.py vectors.json out.h"""
import json
import sys


def main(src, dst):
    with open(src) as f:
        vectors = json.load(f)["vectors"]
    out = ["// Generated from exi_protocol/golden/vectors.json by exi_golden_header.py. Do not edit.",
           "#pragma once", "", "#include <cstddef>", "#include <cstdint>", "",
           "namespace bluefoot::target_test::golden {", "",
           "struct Vector {", "  const char* name;", "  const uint8_t* bytes;", "  size_t len;", "};", ""]
    for i, v in enumerate(vectors):
        data = bytes.fromhex(v["hex"])
        body = ", ".join(f"0x{b:02x}" for b in data)
        out.append(f"inline constexpr uint8_t kBytes{i}[] = {{{body}}};")
    out.append("")
    out.append("inline constexpr Vector kVectors[] = {")
    for i, v in enumerate(vectors):
        out.append(f'    {{"{v["name"]}", kBytes{i}, sizeof(kBytes{i})}},')
    out.append("};")
    out.append(f"inline constexpr size_t kVectorCount = {len(vectors)};")
    out.append("")
    out.append("}  // namespace bluefoot::target_test::golden")
    with open(dst, "w") as f:
        f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
