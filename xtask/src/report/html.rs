//! The report's figures and its HTML form: a section per plot in `REPORT.md` (the plot
//! embedded under its own title), and `REPORT.html`, the same report as one self-contained page
//! (every SVG inline, every PNG as a data URI, a table of contents) for people who would rather look than read.

use std::path::Path;

use crate::error::Result;
use base64::prelude::{BASE64_STANDARD, Engine as _};
use pulldown_cmark::{Options, Parser, html};

/// The title a plot draws at its top (its first text), or its file name.
fn title(dir: &Path, rel: &str) -> String {
    std::fs::read_to_string(dir.join(rel))
        .ok()
        .and_then(|t| {
            let doc = roxmltree::Document::parse(&t).ok()?;
            doc.descendants()
                .find(|n| n.has_tag_name("text"))
                .and_then(|n| n.text())
                .map(|s| s.trim().to_owned())
        })
        .filter(|s| !s.is_empty())
        .unwrap_or_else(|| rel.to_owned())
}

/// The `## Figures` section: every SVG among `files`, in the order the items wrote them, under
/// its title.
pub fn figures(dir: &Path, files: &[String]) -> String {
    // a PNG that has an SVG of the same name (the recurrence plots) is shown as the SVG
    let has_svg = |png: &str| {
        files
            .iter()
            .any(|f| f.strip_suffix(".svg") == png.strip_suffix(".png"))
    };
    let plots: Vec<&String> = files
        .iter()
        .filter(|f| f.ends_with(".svg") || (f.ends_with(".png") && !has_svg(f)))
        .collect();
    if plots.is_empty() {
        return String::new();
    }
    let mut r = String::from(
        "## Figures\n\nEach figure with what the paper shows or claims there and what our files give, side by side.\n\n",
    );
    for rel in plots {
        let t = super::figures::title(rel).unwrap_or_else(|| title(dir, rel));
        r.push_str(&format!("### {t}\n\n![{t}]({rel})\n\n`{rel}`\n\n"));
        if let Some(c) = super::figures::commentary(dir, rel) {
            r.push_str(&c);
        }
    }
    r
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// `REPORT.html` from the report's Markdown: headings numbered as anchors of a table of
/// contents, every `<img>` of an SVG in `dir` replaced by the SVG itself (so the page needs no
/// other file to show its figures), links to tables kept relative.
pub fn html(dir: &Path, markdown: &str) -> Result<String> {
    let mut body = String::new();
    html::push_html(&mut body, Parser::new_ext(markdown, Options::ENABLE_TABLES));
    // anchors and the table of contents, from the h2 and h3 headings
    let mut toc = String::from("<nav><h2>Contents</h2><ul>\n");
    let mut out = String::with_capacity(body.len());
    let mut rest = body.as_str();
    let mut k = 0;
    while let Some(i) = rest.find("<h") {
        let level = rest[i + 2..].chars().next();
        let (Some(level @ ('2' | '3')), true) = (level, rest[i + 3..].starts_with('>')) else {
            out.push_str(&rest[..i + 2]);
            rest = &rest[i + 2..];
            continue;
        };
        let close = format!("</h{level}>");
        let end = rest[i..].find(&close).ok_or("an unclosed heading")? + i;
        let inner = &rest[i + 4..end];
        k += 1;
        out.push_str(&rest[..i]);
        out.push_str(&format!("<h{level} id=\"s{k}\">{inner}{close}"));
        let indent = if level == '3' { " class=\"sub\"" } else { "" };
        toc.push_str(&format!("<li{indent}><a href=\"#s{k}\">{inner}</a></li>\n"));
        rest = &rest[end + close.len()..];
    }
    out.push_str(rest);
    toc.push_str("</ul></nav>\n");
    // inline the figures
    let mut page = String::with_capacity(out.len());
    let mut rest = out.as_str();
    while let Some(i) = rest.find("<img src=\"") {
        let start = i + "<img src=\"".len();
        let end = rest[start..].find('"').ok_or("an unclosed img")? + start;
        let src = &rest[start..end];
        let tag_end = rest[i..].find("/>").ok_or("an unclosed img")? + i + 2;
        page.push_str(&rest[..i]);
        match std::fs::read_to_string(dir.join(src)) {
            Ok(svg) if src.ends_with(".svg") => {
                page.push_str(&format!(
                    "<figure data-src=\"{}\">{}</figure>",
                    escape(src),
                    svg.replacen("<svg ", "<svg role=\"img\" ", 1)
                ));
            }
            _ if src.ends_with(".png") => {
                let png =
                    std::fs::read(dir.join(src)).map_err(|e| format!("REPORT.html: {src}: {e}"))?;
                page.push_str(&format!(
                    "<figure data-src=\"{}\"><img src=\"data:image/png;base64,{}\" alt=\"{}\"></figure>",
                    escape(src),
                    BASE64_STANDARD.encode(png),
                    escape(src)
                ));
            }
            _ => {
                return Err(
                    format!("REPORT.html: {src} is not an SVG or PNG of the folder").into(),
                );
            }
        }
        rest = &rest[tag_end..];
    }
    page.push_str(rest);
    // the contents after the title and its introduction, before the first section
    let first = page.find("<h2").unwrap_or(page.len());
    page.insert_str(first, &toc);
    Ok(format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>Reproduction report</title>\n<style>\nbody {{ font-family: sans-serif; max-width: 1000px; margin: 2em auto; padding: 0 1em; line-height: 1.5; }}\nfigure {{ margin: 1em 0; }}\nfigure svg, figure img {{ max-width: 100%; height: auto; }}\nfigure img {{ image-rendering: pixelated; }}\ntable {{ border-collapse: collapse; }}\ntd, th {{ border: 1px solid #ccc; padding: 0.2em 0.5em; }}\nnav li.sub {{ margin-left: 1.5em; }}\ncode {{ background: #f4f4f4; }}\n</style>\n</head>\n<body>\n{page}</body>\n</html>\n"
    ))
}
