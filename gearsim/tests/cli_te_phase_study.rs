//! `gearsim te-phase-study`: a coarse run writes one sweep per reading on case A and per held-out reading on B and
//! C, and te_phase.md (also on stdout) whose cells agree with each sweep's intervals.json; bad input exits 2.

mod common;
use common::{check_error_cell, decode_png, gearsim, json, markdown_cells, scratch};
use gearsim::plot::boundary_errors::READING_COLOURS;

/// The cells of the table row of te_phase.md that starts with `| name |`, in the table after `heading`.
fn row(report: &str, heading: &str, name: &str) -> Vec<String> {
    let table = report.split(heading).nth(1).expect("heading present");
    let line = table
        .lines()
        .find(|l| l.starts_with(&format!("| {name} |")))
        .unwrap_or_else(|| panic!("no row {name} after {heading}:\n{report}"));
    markdown_cells(line)
}

#[test]
fn coarse_study_writes_every_reading_and_the_held_out_cases() {
    let out = scratch("te-phase");
    let o = gearsim(&[
        "te-phase-study",
        "--omega",
        "0.5:1.5:0.5",
        "--periods",
        "8",
        "--radians-count",
        "2",
        "--held-out",
        "1",
        "--out",
        out.to_str().unwrap(),
    ]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{stderr}");
    let report = std::fs::read_to_string(out.join("te_phase.md")).expect("te_phase.md");
    assert_eq!(String::from_utf8_lossy(&o.stdout), report);
    let readings = ["pair_entry", "shared", "loaded_ste", "radians 3.1416"];
    let mut errors = Vec::new();
    for (i, name) in readings.iter().enumerate() {
        let dir = out
            .join("A")
            .join(format!("{i:02}_{}", name.replace(' ', "_")));
        let file = json(&dir.join("intervals.json"));
        assert_eq!(file["case"], "A", "{name}");
        assert_eq!(
            std::fs::read_to_string(dir.join("regimes.csv"))
                .unwrap()
                .lines()
                .count(),
            1 + 3,
            "{name}"
        );
        let cells = row(&report, "| reading | psi_I", name);
        assert_eq!(cells.len(), 8, "{name}: {cells:?}");
        let mean = &file["comparison_with_model_md"]["mean_abs_error"];
        check_error_cell(&cells[2], mean, name);
        assert_eq!(
            cells[7],
            file["intervals"].as_array().unwrap().len().to_string()
        );
        errors.push(mean.as_f64().unwrap_or(f64::INFINITY));
        let psi: Vec<f64> = cells[1].split(", ").map(|p| p.parse().unwrap()).collect();
        match *name {
            "pair_entry" => assert_eq!(psi, [0.0; 4]),
            "radians 3.1416" => {
                assert!(psi.iter().all(|p| (p - std::f64::consts::PI).abs() < 5e-4))
            }
            // shared: the stiffness phases ϕ_j, loaded_ste a quarter period before them
            "loaded_ste" => {
                let shared: Vec<f64> = row(&report, "| reading | psi_I", "shared")[1]
                    .split(", ")
                    .map(|p| p.parse().unwrap())
                    .collect();
                for (l, s) in psi.iter().zip(&shared) {
                    assert!(
                        (l - (s - std::f64::consts::FRAC_PI_2)).abs() < 2e-3,
                        "{psi:?}"
                    );
                }
            }
            _ => assert!(psi.iter().all(|p| *p != 0.0), "{psi:?}"),
        }
    }
    // held out: the default, shared and the best other reading of case A
    let best = (2..readings.len())
        .min_by(|&a, &b| errors[a].total_cmp(&errors[b]))
        .unwrap();
    for i in [0, 1, best] {
        let name = readings[i];
        let cells = row(&report, "| reading | A mean error", name);
        assert_eq!(cells.len(), 10, "{name}: {cells:?}");
        for (case, cell) in [("B", &cells[2]), ("C", &cells[3])] {
            let dir = out
                .join(case)
                .join(format!("{i:02}_{}", name.replace(' ', "_")));
            let file = json(&dir.join("intervals.json"));
            assert_eq!(file["case"], case);
            // the diagram over the paper's intervals: the bands' pale colours and the points' regime colours
            let png = decode_png(&dir.join("bifurcation_paper.png"));
            assert_eq!((png.width, png.height), (1400, 800), "{name} {case}");
            assert!(png.colours > 20, "{name} {case}: {} colours", png.colours);
            let pale = png.pale_fraction();
            assert!(pale > 0.3, "{name} {case}: bands cover {pale}");
            let plain = decode_png(&dir.join("bifurcation.png")).pale_fraction();
            assert!(
                plain < 0.05,
                "{name} {case}: bifurcation.png has {plain} pale"
            );
            check_error_cell(
                cell,
                &file["comparison_with_model_md"]["mean_abs_error"],
                name,
            );
        }
    }
    let held_out_rows = report
        .split("| reading | A mean error")
        .nth(1)
        .unwrap()
        .lines()
        .filter(|l| l.starts_with("| ") && !l.starts_with("|---"))
        .count();
    assert_eq!(held_out_rows, 3, "{report}");
    // the bar chart of the three held-out readings on A, B, C: three panels, a bar colour per reading
    let chart = decode_png(&out.join("boundary_errors.png"));
    assert_eq!((chart.width, chart.height), (1400, 60 + 3 * 360));
    // each reading's colour at least in its legend key of each panel (20 × 12 pixels) or in its bars
    for colour in &READING_COLOURS[..3] {
        let pixels = chart.count(colour);
        assert!(pixels >= 3 * 200, "{colour:?}: {pixels} pixels");
    }
}

#[test]
fn bad_study_arguments_exit_2_naming_the_value() {
    let out = scratch("te-phase-bad");
    let out = out.to_str().unwrap();
    for (args, words) in [
        (
            vec!["--radians-count", "65"],
            vec!["--radians-count", "65", "0 ..= 64"],
        ),
        (vec!["--omega", "0:1:0.5"], vec!["--omega", "0:1:0.5"]),
        (vec!["--periods", "4"], vec!["--periods", "4", ">= 8"]),
    ] {
        let mut all = vec!["te-phase-study", "--out", out];
        all.extend(args.iter());
        let o = gearsim(&all);
        let message = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{all:?}: {message}");
        for w in words {
            assert!(message.contains(w), "{all:?}: `{message}` lacks `{w}`");
        }
    }
}
