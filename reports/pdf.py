"""The report as PDF: WeasyPrint renders the same HTML with its print stylesheet (A4)."""

from __future__ import annotations


def html_to_pdf(text: str) -> bytes:
    """PDF bytes of a self-contained HTML report; nothing is fetched."""
    from weasyprint import HTML  # imported here: heavy, and only a PDF needs it
    from weasyprint.urls import URLFetcher

    class NoFetch(URLFetcher):
        """The report references nothing; refuse any fetch rather than reach out."""

        def fetch(self, url, headers=None):
            raise ValueError(f"reports fetch nothing ({url})")

    return HTML(string=text, url_fetcher=NoFetch()).write_pdf()
