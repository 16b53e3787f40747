//! `cargo xtask gallery -o DIR [--docs]`: the seed lecture's figures, rendered by illume.
//!
//! The figures live in `examples/gallery/`, one folder per figure (`N-slug/`, ordered by
//! `N`), one scene file per panel (ordered by file name). A folder's `README.md` gives the
//! figure's title (its `# ` line) and the concept it illustrates (the paragraphs after it,
//! with `**bold**` and `` `code` `` marks); a panel's caption is the first comment line of
//! its scene file. The panels are ordinary catalogue scenes
//! (`illume::scene::catalogue`), so the conformance test compares each with its Mesa
//! reference `tests/reference/gallery--FIGURE--PANEL.png`.
//!
//! The task writes `DIR/FIGURE/PANEL.png` for every panel and `DIR/index.html`, which
//! shows each figure's panels with their captions, the concept, and each scene file's text
//! beside its picture. A small script on the page counts the images that loaded and
//! writes "N of M images loaded" at the bottom (the test loads the page in headless
//! Chromium and reads it). With `--docs`, it also writes `docs/gallery/FIGURE.png`: the
//! figure's panels side by side (two per row when there are more than four), the pictures
//! the README shows.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::Context as _;
use illume::scene::CatalogueEntry;

/// Gap between panels in a `--docs` composite, in pixels (transparent).
const GAP: u32 = 4;

/// One figure: a folder of `examples/gallery/`.
#[derive(Clone, Debug)]
pub struct Figure {
    /// The folder name, e.g. `2-shininess`.
    pub slug: String,
    /// The `# ` line of the folder's README.md.
    pub title: String,
    /// The paragraphs after the title (markdown-lite: `**bold**`, `` `code` ``).
    pub concept: Vec<String>,
    /// The panels, in file-name order.
    pub panels: Vec<Panel>,
}

/// One panel: a scene file of a figure.
#[derive(Clone, Debug)]
pub struct Panel {
    /// The scene's catalogue entry (name relative to `examples/gallery/FIGURE/`).
    pub entry: CatalogueEntry,
    /// The first comment line of the scene file, without `# `.
    pub caption: String,
    /// The scene file's text.
    pub source: String,
}

/// The leading number of `N-slug` (folders without one sort last, by name).
fn order_key(slug: &str) -> (u32, String) {
    let n = slug
        .split('-')
        .next()
        .and_then(|n| n.parse().ok())
        .unwrap_or(u32::MAX);
    (n, slug.to_owned())
}

/// Reads every figure of `gallery_dir` (normally `examples/gallery`).
pub fn figures(gallery_dir: &Path) -> anyhow::Result<Vec<Figure>> {
    let mut dirs: Vec<PathBuf> = std::fs::read_dir(gallery_dir)
        .with_context(|| format!("reading {}", gallery_dir.display()))?
        .map(|e| e.map(|e| e.path()))
        .collect::<Result<_, _>>()?;
    dirs.retain(|p| p.is_dir());
    dirs.sort_by_key(|p| order_key(&p.file_name().unwrap_or_default().to_string_lossy()));
    let mut out = Vec::new();
    for dir in dirs {
        let slug = dir
            .file_name()
            .unwrap_or_default()
            .to_string_lossy()
            .into_owned();
        let readme_path = dir.join("README.md");
        let readme = std::fs::read_to_string(&readme_path)
            .with_context(|| format!("reading {}", readme_path.display()))?;
        let (title, concept) = parse_readme(&readme)
            .with_context(|| format!("{}: expected a `# Title` line", readme_path.display()))?;
        let mut panels = Vec::new();
        for entry in
            illume::scene::catalogue(&dir).with_context(|| format!("listing {}", dir.display()))?
        {
            let source = std::fs::read_to_string(&entry.path)
                .with_context(|| format!("reading {}", entry.path.display()))?;
            let caption = source
                .lines()
                .next()
                .and_then(|l| l.strip_prefix('#'))
                .map(|c| c.trim().to_owned())
                .filter(|c| !c.is_empty())
                .with_context(|| {
                    format!(
                        "{}: the first line must be a `# caption` comment",
                        entry.path.display()
                    )
                })?;
            panels.push(Panel {
                entry,
                caption,
                source,
            });
        }
        anyhow::ensure!(!panels.is_empty(), "{}: no scene files", dir.display());
        out.push(Figure {
            slug,
            title,
            concept,
            panels,
        });
    }
    Ok(out)
}

/// Splits a figure README into its title and its paragraphs.
fn parse_readme(text: &str) -> Option<(String, Vec<String>)> {
    let mut lines = text.lines().skip_while(|l| l.trim().is_empty());
    let title = lines.next()?.strip_prefix("# ")?.trim().to_owned();
    let rest: Vec<&str> = lines.collect();
    let concept = rest
        .split(|l| l.trim().is_empty())
        .map(|p| p.iter().map(|l| l.trim()).collect::<Vec<_>>().join(" "))
        .filter(|p| !p.is_empty())
        .collect();
    Some((title, concept))
}

/// Escapes `&`, `<`, `>` and `"` for HTML text and attribute values.
pub fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            c => out.push(c),
        }
    }
    out
}

/// HTML for one markdown-lite paragraph: escaped, `**x**` to `<strong>`, `` `x` `` to `<code>`.
fn inline_markup(text: &str) -> String {
    let escaped = escape(text);
    let mut out = String::new();
    for (i, part) in escaped.split('`').enumerate() {
        if i % 2 == 1 {
            let _ = write!(out, "<code>{part}</code>");
        } else {
            for (j, piece) in part.split("**").enumerate() {
                if j % 2 == 1 {
                    let _ = write!(out, "<strong>{piece}</strong>");
                } else {
                    out.push_str(piece);
                }
            }
        }
    }
    out
}

/// The relative URL of a panel's picture in the output directory.
fn image_path(figure: &Figure, panel: &Panel) -> String {
    format!("{}/{}.png", figure.slug, panel.entry.name)
}

const STYLE: &str = "body{font-family:system-ui,sans-serif;margin:2em auto;max-width:1400px;\
padding:0 1em;background:#fafafa;color:#222}h1{margin-bottom:0.2em}\
section{margin:2.5em 0;border-top:1px solid #ccc}section>p{max-width:60em;line-height:1.45}\
.panels{display:flex;flex-wrap:wrap;gap:1em}.panel{display:flex;gap:0.6em;background:#fff;\
border:1px solid #ddd;border-radius:6px;padding:0.6em}figure{margin:0;width:240px}\
figure img{display:block;image-rendering:pixelated;border:1px solid #bbb}\
figcaption{font-size:0.9em;margin-top:0.4em}pre{margin:0;width:30em;height:222px;\
overflow:auto;font-size:0.72em;background:#f3f3f0;padding:0.5em;border-radius:4px}\
code{background:#eee;padding:0 0.2em;border-radius:3px}#image-check{color:#555}";

/// Counts the images that loaded and reports it in `#image-check`.
const SCRIPT: &str = "window.addEventListener('load',function(){var imgs=document.images,n=0;\
for(var i=0;i<imgs.length;i++){if(imgs[i].complete&&imgs[i].naturalWidth>0){n++}}\
document.getElementById('image-check').textContent=n+' of '+imgs.length+' images loaded';});";

/// The whole `index.html` for `figures` (pictures at [`image_path`]).
pub fn index_html(figures: &[Figure]) -> String {
    let mut h = String::new();
    let panels: usize = figures.iter().map(|f| f.panels.len()).sum();
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <title>illume gallery</title>\n<style>{STYLE}</style>\n<script>{SCRIPT}</script>\n\
         </head>\n<body>\n<h1>illume gallery</h1>\n<p>The figures of the lecture on OpenGL \
         lighting, rendered by illume: {} figures, {panels} panels. Each picture is made by \
         the scene file beside it (<code>examples/gallery/</code>); render one with \
         <code>cargo xtask render SCENE -o OUT.png</code>. Every panel is also compared with \
         Mesa's rendering by <code>cargo test -p illume --test conformance</code>.</p>\n",
        figures.len()
    );
    for f in figures {
        let _ = writeln!(
            h,
            "<section id=\"{}\">\n<h2>{}</h2>",
            escape(&f.slug),
            escape(&f.title)
        );
        for p in &f.concept {
            let _ = writeln!(h, "<p>{}</p>", inline_markup(p));
        }
        h.push_str("<div class=\"panels\">\n");
        for p in &f.panels {
            let src = image_path(f, p);
            let file = format!("examples/gallery/{}/{}.toml", f.slug, p.entry.name);
            let _ = writeln!(
                h,
                "<div class=\"panel\"><figure><img src=\"{}\" width=\"240\" alt=\"{}\">\
                 <figcaption>{}<br><code>{}</code></figcaption></figure>\
                 <pre>{}</pre></div>",
                escape(&src),
                escape(&p.caption),
                inline_markup(&p.caption),
                escape(&file),
                escape(&p.source)
            );
        }
        h.push_str("</div>\n</section>\n");
    }
    h.push_str("<p id=\"image-check\">images not checked yet</p>\n</body>\n</html>\n");
    h
}

/// Renders one panel with illume.
fn render_panel(panel: &Panel) -> anyhow::Result<image::RgbaImage> {
    let scene = crate::render::load_scene(&panel.entry.path, None, None)?;
    let frame = illume::render::render(&scene);
    let bytes: Vec<u8> = frame.pixels.iter().flatten().copied().collect();
    image::RgbaImage::from_raw(frame.width, frame.height, bytes)
        .context("frame buffer does not match its size")
}

/// Lays a figure's panels out in a grid: all in one row up to four, else two per row.
pub fn composite(panels: &[image::RgbaImage]) -> image::RgbaImage {
    let columns = if panels.len() <= 4 { panels.len() } else { 2 }.max(1) as u32;
    let rows = (panels.len() as u32).div_ceil(columns);
    let cell_w = panels.iter().map(|p| p.width()).max().unwrap_or(0);
    let cell_h = panels.iter().map(|p| p.height()).max().unwrap_or(0);
    let width = columns * cell_w + (columns.saturating_sub(1)) * GAP;
    let height = rows * cell_h + (rows.saturating_sub(1)) * GAP;
    let mut out = image::RgbaImage::new(width, height);
    for (i, p) in panels.iter().enumerate() {
        let (c, r) = (i as u32 % columns, i as u32 / columns);
        image::imageops::replace(
            &mut out,
            p,
            i64::from(c * (cell_w + GAP)),
            i64::from(r * (cell_h + GAP)),
        );
    }
    out
}

/// What [`build`] wrote.
#[derive(Debug)]
pub struct Built {
    /// The figures it rendered.
    pub figures: Vec<Figure>,
    /// `DIR/index.html`.
    pub index: PathBuf,
}

/// Renders every panel of `gallery_dir` into `out_dir` and writes `out_dir/index.html`;
/// with `docs_dir`, also one composite PNG per figure there.
pub fn build(gallery_dir: &Path, out_dir: &Path, docs_dir: Option<&Path>) -> anyhow::Result<Built> {
    let figures = figures(gallery_dir)?;
    let total: usize = figures.iter().map(|f| f.panels.len()).sum();
    let bar = indicatif::ProgressBar::new(total as u64).with_style(
        indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} panels {msg}")
            .context("progress bar template")?,
    );
    if let Some(d) = docs_dir {
        std::fs::create_dir_all(d).with_context(|| format!("creating {}", d.display()))?;
    }
    for f in &figures {
        let dir = out_dir.join(&f.slug);
        std::fs::create_dir_all(&dir).with_context(|| format!("creating {}", dir.display()))?;
        let mut images = Vec::new();
        for p in &f.panels {
            bar.set_message(format!("{}/{}", f.slug, p.entry.name));
            let img = render_panel(p).with_context(|| format!("{}", p.entry.path.display()))?;
            let pixels: Vec<[u8; 4]> = img.pixels().map(|px| px.0).collect();
            crate::render::write_png(
                &out_dir.join(image_path(f, p)),
                img.width(),
                img.height(),
                &pixels,
            )?;
            images.push(img);
            bar.inc(1);
        }
        if let Some(d) = docs_dir {
            let img = composite(&images);
            let pixels: Vec<[u8; 4]> = img.pixels().map(|px| px.0).collect();
            let out = d.join(format!("{}.png", f.slug));
            crate::render::write_png(&out, img.width(), img.height(), &pixels)?;
        }
    }
    bar.finish_and_clear();
    let index = out_dir.join("index.html");
    std::fs::write(&index, index_html(&figures))
        .with_context(|| format!("writing {}", index.display()))?;
    Ok(Built { figures, index })
}

/// The `gallery` task; with `check`, the page is then loaded in headless Chromium (which
/// must be installed) and every image must have loaded.
pub fn run(root: &Path, out_dir: &Path, docs: bool, check: bool) -> anyhow::Result<()> {
    let docs_dir = root.join("docs/gallery");
    let built = build(
        &root.join("examples/gallery"),
        out_dir,
        docs.then_some(docs_dir.as_path()),
    )?;
    let panels: usize = built.figures.iter().map(|f| f.panels.len()).sum();
    println!(
        "{} figures, {panels} panels: {}",
        built.figures.len(),
        built.index.display()
    );
    if docs {
        println!("composites in {}", docs_dir.display());
    }
    if check {
        let chromium = find_chromium()
            .context("--check loads the page in Chromium: install it (apt-get install chromium)")?;
        let loaded = check_page(&built, out_dir, Some(&chromium))?;
        println!("{}: {loaded}", chromium.display());
    }
    Ok(())
}

/// Checks a built gallery: one `<img>` per panel in `index.html`, in order, each naming a
/// PNG that exists in `out_dir` with its scene's `[output]` size, and each scene's text and
/// caption on the page. With `chromium`, also loads the page headless and requires the
/// page's own count to read "M of M images loaded" (M the number of panels); returns that
/// sentence, or "not loaded in a browser" without `chromium`.
pub fn check_page(
    built: &Built,
    out_dir: &Path,
    chromium: Option<&Path>,
) -> anyhow::Result<String> {
    let html = std::fs::read_to_string(&built.index)
        .with_context(|| format!("reading {}", built.index.display()))?;
    let sources = image_sources(&html);
    let panels: Vec<(&Figure, &Panel)> = built
        .figures
        .iter()
        .flat_map(|f| f.panels.iter().map(move |p| (f, p)))
        .collect();
    anyhow::ensure!(
        sources.len() == panels.len(),
        "index.html has {} <img>, the gallery {} panels",
        sources.len(),
        panels.len()
    );
    for (src, (f, p)) in sources.iter().zip(&panels) {
        anyhow::ensure!(
            src == &image_path(f, p),
            "<img src={src:?}> for {}",
            p.entry.path.display()
        );
        let img = image::open(out_dir.join(src)).with_context(|| src.clone())?;
        let scene = illume::scene::load(&p.entry.path).map_err(|e| anyhow::anyhow!("{e}"))?;
        anyhow::ensure!(
            (img.width(), img.height()) == (scene.output.width, scene.output.height),
            "{src} is {}x{}, its scene {}x{}",
            img.width(),
            img.height(),
            scene.output.width,
            scene.output.height
        );
        anyhow::ensure!(
            html.contains(&escape(&p.source)),
            "{src}: the scene text is not on the page"
        );
        anyhow::ensure!(
            html.contains(&inline_markup(&p.caption)),
            "{src}: the caption is not on the page"
        );
    }
    let Some(chromium) = chromium else {
        return Ok("not loaded in a browser".to_owned());
    };
    let dom = dump_dom(chromium, &built.index, std::time::Duration::from_secs(120))?;
    anyhow::ensure!(
        image_sources(&dom) == sources,
        "Chromium's DOM lacks some <img>"
    );
    let loaded = format!("{0} of {0} images loaded", panels.len());
    let found = dom
        .split("id=\"image-check\">")
        .nth(1)
        .map(|s| &s[..s.find('<').unwrap_or(s.len())]);
    anyhow::ensure!(
        found == Some(loaded.as_str()),
        "expected {loaded:?} in Chromium's DOM, found {found:?}"
    );
    Ok(loaded)
}

/// The Chromium binary, if one is installed (Debian's `chromium` package).
pub fn find_chromium() -> Option<PathBuf> {
    let path = std::env::var_os("PATH")?;
    ["chromium", "chromium-browser", "google-chrome"]
        .iter()
        .flat_map(|name| std::env::split_paths(&path).map(move |d| d.join(name)))
        .find(|p| p.is_file())
}

/// Loads `index` in headless Chromium and returns the DOM after the load event
/// (`--dump-dom`), killing Chromium after `timeout`.
pub fn dump_dom(
    chromium: &Path,
    index: &Path,
    timeout: std::time::Duration,
) -> anyhow::Result<String> {
    use std::process::{Command, Stdio};
    let profile = std::env::temp_dir().join(format!("illume-chromium-{}", std::process::id()));
    let index = index
        .canonicalize()
        .with_context(|| format!("{}", index.display()))?;
    let mut child = Command::new(chromium)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--no-first-run",
            "--allow-file-access-from-files",
            "--virtual-time-budget=5000",
        ])
        .arg(format!("--user-data-dir={}", profile.display()))
        .arg("--dump-dom")
        .arg(format!("file://{}", index.display()))
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .with_context(|| format!("starting {}", chromium.display()))?;
    let mut stdout = child.stdout.take().context("chromium's stdout")?;
    let reader = std::thread::spawn(move || {
        let mut s = String::new();
        std::io::Read::read_to_string(&mut stdout, &mut s).map(|_| s)
    });
    let start = std::time::Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait()? {
            break status;
        }
        if start.elapsed() > timeout {
            let _ = child.kill();
            let _ = child.wait();
            let _ = std::fs::remove_dir_all(&profile);
            anyhow::bail!("chromium did not finish within {timeout:?}");
        }
        std::thread::sleep(std::time::Duration::from_millis(100));
    };
    let dom = reader
        .join()
        .map_err(|_| anyhow::anyhow!("reader thread panicked"))??;
    let _ = std::fs::remove_dir_all(&profile);
    anyhow::ensure!(status.success(), "chromium failed: {status}");
    Ok(dom)
}

/// The `src` of every `<img>` in `html`, in order.
pub fn image_sources(html: &str) -> Vec<String> {
    html.split("<img ")
        .skip(1)
        .filter_map(|tag| {
            let rest = &tag[tag.find("src=\"")? + 5..];
            Some(rest[..rest.find('"')?].replace("&amp;", "&"))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn root() -> PathBuf {
        crate::workspace_root()
    }

    #[test]
    fn escape_and_markup() {
        assert_eq!(escape("a<b & \"c\">"), "a&lt;b &amp; &quot;c&quot;&gt;");
        assert_eq!(
            inline_markup("**Flat** is `n.l < 1` & more"),
            "<strong>Flat</strong> is <code>n.l &lt; 1</code> &amp; more"
        );
        assert_eq!(
            image_sources("<p><img src=\"a/b.png\" alt=\"x\"><img alt=\"y\" src=\"c&amp;d.png\">"),
            ["a/b.png", "c&d.png"]
        );
    }

    #[test]
    fn figures_follow_the_lecture() {
        let figures = figures(&root().join("examples/gallery")).expect("examples/gallery");
        let slugs: Vec<&str> = figures.iter().map(|f| f.slug.as_str()).collect();
        assert_eq!(
            slugs,
            [
                "1-components",
                "2-shininess",
                "3-attenuation",
                "4-viewer",
                "5-spotlight",
                "6-shading",
                "7-normals",
                "8-culling",
                "9-shadows",
                "10-frames"
            ]
        );
        for f in &figures {
            assert!(!f.concept.is_empty(), "{}: no concept text", f.slug);
            assert!(f.panels.len() >= 2, "{}: a figure compares panels", f.slug);
        }
        // Every panel is a catalogue scene, so the conformance test covers it.
        let catalogue = illume::scene::catalogue(&root().join("examples")).unwrap();
        for f in &figures {
            for p in &f.panels {
                let name = format!("gallery--{}--{}", f.slug, p.entry.name);
                assert!(
                    catalogue.iter().any(|e| e.name == name),
                    "{name} is not in the catalogue"
                );
                assert!(
                    root().join(format!("tests/reference/{name}.png")).is_file(),
                    "{name} has no reference image: run `cargo xtask bless gallery`"
                );
            }
        }
    }

    /// Renders the whole gallery into a temporary directory and checks the page
    /// ([`check_page`]): every `<img>` names an existing PNG of its panel's size; where
    /// Chromium is installed (required under CI) the page is loaded headless and reports
    /// every image loaded.
    #[test]
    fn the_gallery_page_loads_with_every_image() {
        let out = std::env::temp_dir().join(format!("illume-gallery-test-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&out);
        let docs = out.join("docs");
        let built = build(&root().join("examples/gallery"), &out, Some(&docs)).unwrap();
        let panels: usize = built.figures.iter().map(|f| f.panels.len()).sum();
        for f in &built.figures {
            let composite = image::open(docs.join(format!("{}.png", f.slug))).unwrap();
            let n = f.panels.len() as u32;
            let (cols, rows) = if n <= 4 { (n, 1) } else { (2, n.div_ceil(2)) };
            assert_eq!(
                (composite.width(), composite.height()),
                (cols * 240 + (cols - 1) * GAP, rows * 180 + (rows - 1) * GAP),
                "{}",
                f.slug
            );
        }
        let chromium = find_chromium();
        if chromium.is_none() {
            assert!(
                std::env::var_os("CI").is_none(),
                "CI must load the page in Chromium: install Debian's `chromium` package"
            );
            eprintln!("chromium is not installed: checking the HTML and files only");
        }
        let report = check_page(&built, &out, chromium.as_deref()).unwrap();
        if chromium.is_some() {
            assert_eq!(report, format!("{panels} of {panels} images loaded"));
        }
        // A missing picture is caught, by the file check and by the browser.
        std::fs::remove_file(out.join(image_path(&built.figures[0], &built.figures[0].panels[0])))
            .unwrap();
        let err = check_page(&built, &out, None).unwrap_err();
        assert!(format!("{err:#}").contains("1-ambient.png"), "{err:#}");
        std::fs::remove_dir_all(&out).unwrap();
    }
}
