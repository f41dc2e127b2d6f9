"""Generate the model part of ``marine_dynamics/_native.pyi`` from the binding's model table.

The table (``crates/marine-py/src/models/mod.rs``, exported as ``_native._model_table()``) lists
the base class ``Model`` and every model class with the stub text of its own members, its
constructor's environment keywords (written where the text says ``{environment}``, or as the
whole ``__new__`` where it says ``{__new__}``) and the
members its ``model_methods!`` block writes (``speed``, matrices, getters; their docstrings are
the Rust doc comments). This script writes the classes between the marker comments of
``_native.pyi``; with ``--check`` it writes nothing and exits with status 1 when the committed
stub differs from the generated one.

    python python/tools/gen_stubs.py            # rewrite the stub
    python python/tools/gen_stubs.py --check    # CI: fail on a stale stub
"""

from __future__ import annotations

import argparse
import difflib
import re
import sys
from pathlib import Path

BEGIN = "# <generated: models> (python/tools/gen_stubs.py; edit the model table, not this block)"
END = "# </generated: models>"
STUB = Path(__file__).resolve().parents[1] / "marine_dynamics" / "_native.pyi"
ENVIRONMENT = "{environment}"  # the environment keywords, inside a ``__new__``
CONSTRUCTOR = "{__new__}"  # a ``__new__`` that takes only the environment keywords
# The Rust types of generated getters and their Python types.
PY_TYPES = {
    "f64": "float",
    "(f64, f64)": "tuple[float, float]",
    "(f64, f64, f64)": "tuple[float, float, float]",
}


def _docstring(doc: str) -> str:
    """A Rust doc comment as a stub docstring (Markdown code spans become reST literals)."""
    text = " ".join(line.strip() for line in doc.splitlines() if line.strip())
    return re.sub(r"(?<!`)`([^`]+)`(?!`)", r"``\1``", text)


def _member(kind: str, name: str, ty: str, doc: str) -> list[str]:
    """The stub lines of one member written by ``model_methods!``."""
    if kind == "speed":
        lines = [f"    def {name}(self, x: ArrayLike) -> float:"]
    elif kind == "matrix":
        lines = [f"    def {name}(self) -> _F:"]
    elif kind == "getter":
        if ty not in PY_TYPES:
            sys.exit(f"gen_stubs.py: no Python type for the Rust type {ty!r} of {name}")
        lines = ["    @property", f"    def {name}(self) -> {PY_TYPES[ty]}:"]
    else:
        sys.exit(f"gen_stubs.py: unknown member kind {kind!r} of {name}")
    text = _docstring(doc)
    if text:
        lines.append(f'        """{text}"""')
    else:
        lines[-1] += " ..."
    return lines


def _body(row: dict) -> str:
    """A class's stub text with its environment keywords and generated members."""
    params = [f"{param}," for _, param in row["environment"]]
    lines = []
    for line in row["stub"].strip("\n").splitlines():
        indent = line[: len(line) - len(line.lstrip())]
        if line.strip() == ENVIRONMENT:
            lines += [indent + p for p in params]
        elif line.strip() == CONSTRUCTOR:
            inner = indent + "    "
            lines += [f"{indent}def __new__(", f"{inner}cls,", *(inner + p for p in params)]
            lines.append(f"{indent}) -> {row['class']}: ...")
        else:
            lines.append(line)
    for member in row["members"]:
        lines += _member(*member)
    return "\n".join(lines)


def generate() -> str:
    """The generated block, markers included."""
    from marine_dynamics import _native

    rows = _native._model_table()
    out = [BEGIN]
    for row in rows:
        name = row["class"]
        out.append("")
        if name == "Model":
            out.append("@disjoint_base")  # a native base: no layout shared with other bases
            out.append("class Model:")
        else:
            forms = ", ".join(f"{f} ({nx} states, {nu} inputs)" for f, nx, nu in row["forms"])
            out.append(f"# {name}: {forms}")
            out.append("@final")
            out.append(f"class {name}(Model):")
        body = _body(row)
        out.append(body if body.strip() else "    ...")
    out.append("")
    out.append("# Every model the Simulator, the trials, trim and linearisation accept.")
    out.append("_Model = Model")
    out.append(END)
    return "\n".join(out) + "\n"


def splice(text: str, block: str) -> str:
    """``text`` with the generated block replaced by ``block``."""
    try:
        start = text.index(BEGIN)
        end = text.index(END, start) + len(END) + 1
    except ValueError:
        sys.exit(f"{STUB}: the markers {BEGIN!r} ... {END!r} are missing")
    return text[:start] + block + text[end:]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="fail if the stub is stale")
    args = parser.parse_args()
    old = STUB.read_text()
    new = splice(old, generate())
    if args.check:
        if new != old:
            diff = difflib.unified_diff(
                old.splitlines(), new.splitlines(), "committed", "generated", lineterm=""
            )
            print("\n".join(diff))
            print(f"{STUB} is stale: run python python/tools/gen_stubs.py", file=sys.stderr)
            return 1
        return 0
    STUB.write_text(new)
    return 0


if __name__ == "__main__":
    sys.exit(main())
