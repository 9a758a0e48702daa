"""``auvsim designs|scenarios|studies list|show NAME``: the documents shipped with the package."""

from __future__ import annotations

import argparse

from auvsim_cli.common import dumps
from auvsim_core.api import library

HELP = {
    "designs": ("list or show the shipped demo designs", "names and one-line descriptions"),
    "scenarios": ("list or show the shipped demo scenarios", "names and one-line descriptions"),
    "studies": ("list or show the shipped example studies", "names, kinds and one-line descriptions"),
}
"""Each kind's help: its group's, then its ``list``'s (a study's list names its kind)."""


def register(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    for kind in library.KINDS:
        group_help, list_help = HELP[kind]
        parser = sub.add_parser(kind, help=group_help)
        actions = parser.add_subparsers(dest="action", required=True, metavar="ACTION")
        actions.add_parser("list", help=list_help).set_defaults(func=_list, kind=kind)
        show = actions.add_parser("show", help=f"print a {library.ONE[kind]} document")
        show.add_argument("name", choices=library.names(kind))
        show.set_defaults(func=_show, kind=kind)


def _list(args: argparse.Namespace) -> int:
    names = library.names(args.kind)
    width = max(map(len, names)) + 2
    for name in names:
        doc = library.load(args.kind, name)
        kind = f"{doc.get('kind', ''):<13} " if args.kind == "studies" else ""
        print(f"{name:<{width}} {kind}{str(doc.get('description', ''))[:100]}")
    return 0


def _show(args: argparse.Namespace) -> int:
    print(dumps(library.load(args.kind, args.name)), end="")
    return 0
