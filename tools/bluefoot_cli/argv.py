"""Negative numbers as option values, through argparse's public behaviour only.

argparse reads "-5" and "-.5" as numbers but takes "-1e-3", "-inf", "-0x10" or a list such as
"-0.1,0.2,0" for unknown options. Its documented rule is that only a string starting with a
prefix character ('-') can be an option, so before parsing, every argument that is a negative
number in a notation the commands accept (float(), int(x, 0), comma-separated lists of them) gets
one leading space: argparse then always takes it as a value, float() and int() ignore the space,
and parse_args() removes it again from every value left as text.
"""
import re

_NUMBER = r"(?:\d+\.?\d*(?:[eE][-+]?\d+)?|\.\d+(?:[eE][-+]?\d+)?|0[xX][0-9a-fA-F]+|inf(?:inity)?|nan)"
NEGATIVE_NUMBER = re.compile(rf"^-{_NUMBER}(?:,\s*-?{_NUMBER})*,?$", re.IGNORECASE)
_MARK = " "


def protect(argv):
    """`argv` with every negative number marked as a value."""
    return [_MARK + a if NEGATIVE_NUMBER.match(a) else a for a in argv]


def _unmark(v):
    if isinstance(v, str) and v.startswith(_MARK) and NEGATIVE_NUMBER.match(v[len(_MARK):]):
        return v[len(_MARK):]
    if isinstance(v, list):
        return [_unmark(x) for x in v]
    return v


def parse_args(parser, argv):
    """parser.parse_args(argv), with negative numbers in any notation taken as values."""
    ns = parser.parse_args(protect(argv))
    for k, v in vars(ns).items():
        setattr(ns, k, _unmark(v))
    return ns
