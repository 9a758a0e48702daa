"""A written export: the file's text, its name and media type (numpy-free, for the facade's types)."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Export:
    """A written export: the file's text and how to serve it.

    Parameters
    ----------
    text : str
        The file.
    filename : str
        ``<design>.<extension>``.
    media_type : str
        Its media type.
    """

    text: str
    filename: str
    media_type: str
