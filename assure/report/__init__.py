"""The HTML safety report: one self-contained file a reviewer can read offline and print."""

from typing import Any

__all__ = ["build_context", "render_html", "render_report"]


def __getattr__(name: str) -> Any:
    # Loaded on first use (PEP 562): importing a submodule such as text_tables must not pull
    # in the renderer and matplotlib, which the commands that write no report never use.
    if name in __all__:
        from assure.report import html_report

        return getattr(html_report, name)
    raise AttributeError(f"module 'assure.report' has no attribute {name!r}")
