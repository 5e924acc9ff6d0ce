//! The run folder: tables as JSON and CSV, plots as SVG, and `report.md`.
//!
//! A run is a folder, like an OpenFOAM case: inputs, results, logs. Every file is written
//! to a temporary name and renamed into place, so an interrupted or failed run leaves only
//! complete files behind; the report lists the stages that did not finish.

use plotters::prelude::*;
use serde::Serialize;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Errors while writing run outputs.
#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    /// A file could not be written.
    #[error("cannot write {path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// A value could not be serialised.
    #[error("cannot serialise {what}: {message}")]
    Serialise {
        /// What was being written.
        what: String,
        /// The serialiser's message.
        message: String,
    },
    /// A plot could not be drawn.
    #[error("cannot draw plot {path}: {message}")]
    Plot {
        /// The plot file.
        path: PathBuf,
        /// The backend's message.
        message: String,
    },
}

/// One named curve of a line plot.
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend label.
    pub label: String,
    /// The points (x, y).
    pub points: Vec<(f64, f64)>,
    /// Draw markers only (reference data) instead of a line.
    pub markers: bool,
}

impl Series {
    /// A line series.
    pub fn line(label: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Self {
            label: label.into(),
            points,
            markers: false,
        }
    }

    /// A marker-only series, for reference data.
    pub fn markers(label: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Self {
            label: label.into(),
            points,
            markers: true,
        }
    }
}

/// Axis and title text of a plot.
#[derive(Debug, Clone)]
pub struct PlotLabels<'a> {
    /// Title above the plot.
    pub title: &'a str,
    /// x-axis label.
    pub x: &'a str,
    /// y-axis label.
    pub y: &'a str,
}

/// A run folder being filled.
#[derive(Debug)]
pub struct RunFolder {
    dir: PathBuf,
}

impl RunFolder {
    /// Creates (or reuses) the folder.
    pub fn create(dir: &Path) -> Result<Self, ReportError> {
        std::fs::create_dir_all(dir).map_err(|source| ReportError::Io {
            path: dir.to_owned(),
            source,
        })?;
        Ok(Self {
            dir: dir.to_owned(),
        })
    }

    /// The folder's path.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// The path of a file inside the folder.
    pub fn path(&self, name: &str) -> PathBuf {
        self.dir.join(name)
    }

    /// Writes `bytes` to `name` atomically (temporary file, then rename).
    pub fn write_bytes(&self, name: &str, bytes: &[u8]) -> Result<PathBuf, ReportError> {
        let path = self.path(name);
        let tmp = self.path(&format!(".{name}.partial"));
        let io = |source| ReportError::Io {
            path: path.clone(),
            source,
        };
        std::fs::write(&tmp, bytes).map_err(io)?;
        std::fs::rename(&tmp, &path).map_err(io)?;
        Ok(path)
    }

    /// Writes `name` through `write`, which gets a temporary path with the same extension
    /// (writers such as vtkio choose the format by it), then renames: a reader never sees
    /// a half-written file.
    pub fn write_via<E: std::fmt::Display>(
        &self,
        name: &str,
        write: impl FnOnce(&Path) -> Result<(), E>,
    ) -> Result<PathBuf, ReportError> {
        let path = self.path(name);
        let tmp = self.path(&format!(".partial.{name}"));
        let io = |source| ReportError::Io {
            path: path.clone(),
            source,
        };
        write(&tmp).map_err(|e| io(std::io::Error::other(e.to_string())))?;
        std::fs::rename(&tmp, &path).map_err(io)?;
        Ok(path)
    }

    /// Writes `value` as pretty JSON.
    pub fn write_json<T: Serialize>(&self, name: &str, value: &T) -> Result<PathBuf, ReportError> {
        let text = serde_json::to_string_pretty(value).map_err(|e| ReportError::Serialise {
            what: name.into(),
            message: e.to_string(),
        })?;
        self.write_bytes(name, text.as_bytes())
    }

    /// Writes a CSV table with a header row.
    pub fn write_csv(
        &self,
        name: &str,
        header: &[&str],
        rows: &[Vec<f64>],
    ) -> Result<PathBuf, ReportError> {
        let mut text = header.join(",");
        text.push('\n');
        for row in rows {
            let cells: Vec<String> = row.iter().map(|v| format!("{v:.8e}")).collect();
            text.push_str(&cells.join(","));
            text.push('\n');
        }
        self.write_bytes(name, text.as_bytes())
    }

    /// Draws an SVG line plot.
    pub fn line_plot(
        &self,
        name: &str,
        labels: &PlotLabels<'_>,
        series: &[Series],
    ) -> Result<PathBuf, ReportError> {
        let path = self.path(name);
        let svg = render_line_plot(labels, series).map_err(|message| ReportError::Plot {
            path: path.clone(),
            message,
        })?;
        self.write_bytes(name, svg.as_bytes())
    }
}

/// Renders a line plot to an SVG string.
pub fn render_line_plot(labels: &PlotLabels<'_>, series: &[Series]) -> Result<String, String> {
    let (x_range, y_range) = plot_ranges(series);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (800, 500)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let mut chart = ChartBuilder::on(&root)
            .caption(labels.title, ("sans-serif", 20))
            .margin(15)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(x_range, y_range)
            .map_err(|e| e.to_string())?;
        chart
            .configure_mesh()
            .x_desc(labels.x)
            .y_desc(labels.y)
            .draw()
            .map_err(|e| e.to_string())?;
        for (i, s) in series.iter().enumerate() {
            let colour = Palette99::pick(i).to_rgba();
            if s.markers {
                chart
                    .draw_series(
                        s.points
                            .iter()
                            .map(|&p| Circle::new(p, 4, colour.stroke_width(2))),
                    )
                    .map_err(|e| e.to_string())?
                    .label(s.label.clone())
                    .legend(move |(x, y)| Circle::new((x + 10, y), 4, colour.stroke_width(2)));
            } else {
                chart
                    .draw_series(LineSeries::new(
                        s.points.iter().copied(),
                        colour.stroke_width(2),
                    ))
                    .map_err(|e| e.to_string())?
                    .label(s.label.clone())
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2))
                    });
            }
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(|e| e.to_string())?;
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(svg)
}

fn plot_ranges(series: &[Series]) -> (std::ops::Range<f64>, std::ops::Range<f64>) {
    let points = series
        .iter()
        .flat_map(|s| s.points.iter())
        .filter(|p| p.0.is_finite() && p.1.is_finite());
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for &(x, y) in points {
        x0 = x0.min(x);
        x1 = x1.max(x);
        y0 = y0.min(y);
        y1 = y1.max(y);
    }
    if x0 > x1 {
        return (0.0..1.0, 0.0..1.0);
    }
    let pad = |a: f64, b: f64| {
        let d = if b > a {
            0.05 * (b - a)
        } else {
            0.5 * a.abs().max(1e-12)
        };
        (a - d)..(b + d)
    };
    (pad(x0, x1), pad(y0, y1))
}

/// A Markdown report under construction.
#[derive(Debug, Default, Clone)]
pub struct Markdown {
    text: String,
}

impl Markdown {
    /// A report with a top-level title.
    pub fn new(title: &str) -> Self {
        Self {
            text: format!("# {title}\n\n"),
        }
    }

    /// A section heading.
    pub fn heading(&mut self, text: &str) -> &mut Self {
        let _ = write!(self.text, "## {text}\n\n");
        self
    }

    /// A paragraph.
    pub fn paragraph(&mut self, text: &str) -> &mut Self {
        let _ = write!(self.text, "{text}\n\n");
        self
    }

    /// A table with a header row.
    pub fn table(&mut self, header: &[&str], rows: &[Vec<String>]) -> &mut Self {
        let _ = writeln!(self.text, "| {} |", header.join(" | "));
        let _ = writeln!(self.text, "|{}", "---|".repeat(header.len()));
        for row in rows {
            let _ = writeln!(self.text, "| {} |", row.join(" | "));
        }
        self.text.push('\n');
        self
    }

    /// An embedded image (a file in the run folder).
    pub fn image(&mut self, alt: &str, file: &str) -> &mut Self {
        let _ = write!(self.text, "![{alt}]({file})\n\n");
        self
    }

    /// The text so far.
    pub fn as_str(&self) -> &str {
        &self.text
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn files_are_written_whole_and_plots_are_svg() {
        let dir = std::env::temp_dir().join(format!("brash-report-{}", std::process::id()));
        let run = RunFolder::create(&dir).unwrap();
        run.write_csv("t.csv", &["a", "b"], &[vec![1.0, 2.0]])
            .unwrap();
        let csv = std::fs::read_to_string(run.path("t.csv")).unwrap();
        assert_eq!(csv.lines().count(), 2);
        let labels = PlotLabels {
            title: "t",
            x: "x",
            y: "y",
        };
        let s = [Series::line("a", vec![(0.0, 0.0), (1.0, 1.0)])];
        run.line_plot("p.svg", &labels, &s).unwrap();
        let svg = std::fs::read_to_string(run.path("p.svg")).unwrap();
        assert!(svg.starts_with("<svg"));
        assert!(!run.path(".p.svg.partial").exists());
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn markdown_table_has_one_row_per_entry() {
        let mut md = Markdown::new("r");
        md.table(&["a", "b"], &[vec!["1".into(), "2".into()]]);
        assert_eq!(md.as_str().matches('\n').count(), 6);
    }
}
