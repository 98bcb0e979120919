"""The report's one stylesheet, inline in the HTML: screen, and print (A4) for the PDF."""

CSS = """
body { font-family: "DejaVu Sans", sans-serif; font-size: 10pt; line-height: 1.35;
  color: #222; max-width: 190mm; margin: 0 auto; padding: 1em; }
h1 { font-size: 17pt; margin: 0 0 0.2em; string-set: report-title content(); }
h2 { font-size: 13.5pt; border-bottom: 1px solid #bbb; margin-top: 1.6em; padding-bottom: 2px; }
h3 { font-size: 11pt; margin: 1.2em 0 0.4em; }
p.kind { color: #555; margin: 0 0 0.6em; }
p.description { font-style: italic; color: #444; }
ul.summary { padding-left: 0; list-style: none; }
ul.summary li { border-left: 4px solid #999; padding: 2px 8px; margin: 4px 0; }
ul.summary li.good { border-color: #27ae60; }
ul.summary li.bad { border-color: #c0392b; }
figure { margin: 1.2em 0; break-inside: avoid; page-break-inside: avoid; }
figure svg { display: block; width: 100%; height: auto; }
figcaption { font-size: 8.5pt; color: #444; margin-top: 0.3em; }
figure.missing p { border: 1px dashed #c0392b; color: #8b1a1a; padding: 1em; margin: 0; }
table { border-collapse: collapse; width: 100%; font-size: 8.5pt; margin: 0.6em 0 1.2em; }
caption { caption-side: top; text-align: left; font-weight: bold; padding-bottom: 0.3em; }
th, td { border-bottom: 1px solid #ddd; padding: 2px 5px; text-align: left; vertical-align: top; }
th { background: #f0f2f4; }
tr.flagged td { background: #fde2e2; color: #8b1a1a; font-weight: bold; }
p.note { font-size: 8.5pt; color: #555; }
footer { margin-top: 2em; font-size: 8pt; color: #777; }
@page { size: A4; margin: 14mm 14mm 16mm;
  @bottom-left { content: string(report-title); font: 7.5pt "DejaVu Sans", sans-serif;
    color: #666; }
  @bottom-right { content: "page " counter(page) " of " counter(pages);
    font: 7.5pt "DejaVu Sans", sans-serif; color: #666; } }
@media print {
  body { max-width: none; margin: 0; padding: 0; font-size: 9.5pt; }
  section.chapter { break-before: page; }
  h2, h3, caption { break-after: avoid; }
  tr { break-inside: avoid; }
  thead { display: table-header-group; }
}
"""
