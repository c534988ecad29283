//! Parses the third-party example files in `tests/fixtures/data` and checks
//! concrete facts about each.

use gaitwave::parse::{parse, Content, Layout, ParseOptions, Parsed};
use gaitwave::track::Tracks;

/// `tests/fixtures/data`: unchanged third-party copies, listed with their licences in its README.
const DATA: &str = gaitwave_fixtures::DATA;

fn read(rel: &str) -> String {
    let path = format!("{DATA}/{rel}");
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

fn parse_file(rel: &str, individual: Option<&str>) -> Parsed {
    let options = ParseOptions {
        individual: individual.map(str::to_owned),
    };
    parse(&read(rel), &options).unwrap_or_else(|e| panic!("{rel}: {e}"))
}

fn tracks(p: &Parsed) -> &Tracks {
    match &p.content {
        Content::Tracks(t) => t,
        Content::Signals(_) => panic!("expected tracks"),
    }
}

fn names(t: &Tracks) -> Vec<&str> {
    t.points.iter().map(|p| p.name.as_str()).collect()
}

const HORSES: [(&str, usize); 5] = [
    ("20210201_JONES_WALK_12_1612185743461", 128),
    ("20210201_cojac_walk_44_1612197647308", 81),
    ("20210315_bob_walk_71_1615833744276", 91),
    ("20210201_rico_walk_0_1612214095930", 49),
    ("20210315_tula_walk_40_1615829530225", 126),
];

const HORSE_POINTS: [&str; 16] = [
    "Nostril",
    "Poll",
    "Withers",
    "RightKnee",
    "RightFrontFetlock",
    "RightFrontHoof",
    "LeftKnee",
    "LeftFrontFetlock",
    "LeftFrontHoof",
    "Hip",
    "RightHock",
    "RightHindFetlock",
    "RightHindHoof",
    "LeftHock",
    "LeftHindFetlock",
    "LeftHindHoof",
];

#[test]
fn horses() {
    for (stem, frames) in HORSES {
        let p = parse_file(&format!("niknejad-dlc-horse/{stem}.csv"), None);
        assert_eq!(p.layout, Layout::DeepLabCut, "{stem}");
        assert!(p.individuals.is_empty());
        assert!(p.warnings.is_empty(), "{stem}: {:?}", p.warnings);
        let t = tracks(&p);
        assert_eq!(t.frames(), frames, "{stem}");
        let expected: Vec<f64> = (0..frames).map(|i| i as f64).collect();
        assert_eq!(t.frame_index, expected, "{stem}");
        assert_eq!(names(t), HORSE_POINTS, "{stem}");
        for point in &t.points {
            let lik = point.likelihood.as_ref().expect("likelihood");
            assert!(
                lik.iter().all(|l| (0.0..=1.0).contains(l)),
                "{stem} {}",
                point.name
            );
            assert!(point.x_px.iter().all(|v| v.is_finite()));
        }
    }
}

#[test]
fn jones_first_values() {
    let p = parse_file(
        "niknejad-dlc-horse/20210201_JONES_WALK_12_1612185743461.csv",
        None,
    );
    let nostril = tracks(&p).point("Nostril").unwrap();
    assert_eq!(nostril.x_px[0], 1692.2235107421875);
    assert_eq!(nostril.y_px[0], 572.7105712890625);
    assert_eq!(nostril.likelihood.as_ref().unwrap()[0], 0.9981739521026611);
}

#[test]
fn dlc_video_single_animal() {
    let p = parse_file(
        "deeplabcut-format-examples/video_singleanimal_reachingvideo1shortDLC_resnet50_TESTNov4shuffle1_10.csv",
        None,
    );
    let t = tracks(&p);
    assert_eq!(names(t), ["bodypart1", "bodypart2", "bodypart3", "objectA"]);
    assert_eq!(t.frame_index, (0..12).map(f64::from).collect::<Vec<_>>());
    assert!(t.points.iter().all(|p| p.likelihood.is_some()));
    assert!(p.warnings.is_empty(), "{:?}", p.warnings);
}

#[test]
fn dlc_labelled_single_animal_sorted_by_image_number() {
    let rel =
        "deeplabcut-format-examples/labeled_singleanimal_1col-index_CollectedData_Mackenzie.csv";
    let p = parse_file(rel, None);
    let t = tracks(&p);
    assert_eq!(
        names(t),
        ["Hand", "Finger1", "Tongue", "Joystick1", "Joystick2"]
    );
    assert!(t.points.iter().all(|p| p.likelihood.is_none()));
    // The frame numbers are the image numbers of the index column, in increasing order.
    let mut expected: Vec<f64> = read(rel)
        .lines()
        .skip(3)
        .filter_map(|l| l.split(',').next())
        .map(|img| {
            let name = img.rsplit('/').next().unwrap();
            let digits: String = name.chars().filter(char::is_ascii_digit).collect();
            digits.parse::<f64>().unwrap()
        })
        .collect();
    expected.sort_by(f64::total_cmp);
    assert_eq!(t.frame_index, expected);
    assert_eq!(t.frame_index[0], 5.0);
    assert_eq!(t.frames(), 55);
    // img005: Tongue unlabelled (empty cells).
    let tongue = t.point("Tongue").unwrap();
    assert!(tongue.x_px[0].is_nan() && tongue.y_px[0].is_nan());
    assert_eq!(t.point("Hand").unwrap().x_px[0], 185.25173502386923);
}

#[test]
fn dlc_labelled_multi_animal() {
    let rel =
        "deeplabcut-format-examples/labeled_multianimal_3col-index_CollectedData_dlc_team.csv";
    let p = parse_file(rel, None);
    assert_eq!(p.individuals, ["individual1", "individual2", "individual3"]);
    assert_eq!(p.individual.as_deref(), Some("individual1"));
    assert!(
        p.warnings.iter().any(|w| w.contains("sorted")),
        "{:?}",
        p.warnings
    );
    let t = tracks(&p);
    assert_eq!(t.frame_index, [5.0, 11.0, 12.0, 17.0, 26.0]);
    assert_eq!(
        names(t),
        ["bodypart1", "bodypart2", "bodypart3", "corner1", "corner2"]
    );
    // img26 is the first data row: individual1 bodypart1 = (104.605, 99.957).
    let bp1 = t.point("bodypart1").unwrap();
    assert_eq!(bp1.x_px[4], 104.605);
    assert!(bp1.x_px[0].is_nan(), "img05 has only the corners");
    assert_eq!(t.point("corner1").unwrap().x_px[0], 116.631);

    let p = parse_file(rel, Some("individual2"));
    let bp1 = tracks(&p).point("bodypart1").unwrap();
    assert_eq!(bp1.x_px[4], 125.572);
    assert!(bp1.x_px[1].is_nan(), "img11: individual2 unlabelled");

    let e = parse(
        &read(rel),
        &ParseOptions {
            individual: Some("individual9".into()),
        },
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("\"individual1\", \"individual2\", \"individual3\""),
        "{e}"
    );
}

#[test]
fn dlc_video_multi_animal() {
    let rel = "deeplabcut-format-examples/video_multianimal_m3v1mp4shortDLC_effnet_b0_multi_mouseApr12shuffle1_5_el_filtered.csv";
    let p = parse_file(rel, Some("individual3"));
    assert_eq!(p.individuals, ["individual1", "individual2", "individual3"]);
    assert_eq!(p.individual.as_deref(), Some("individual3"));
    let t = tracks(&p);
    assert_eq!(t.frame_index, (0..31).map(f64::from).collect::<Vec<_>>());
    assert_eq!(
        names(t),
        ["bodypart1", "bodypart2", "bodypart3", "corner1", "corner2"]
    );
    let bp1 = t.point("bodypart1").unwrap();
    assert!(bp1.x_px[0].is_nan(), "whole individual empty on frame 0");
    assert_eq!(t.point("corner1").unwrap().x_px[0], 135.268);
    assert!(t.points.iter().all(|p| p.likelihood.is_some()));
}

#[test]
fn dlc_3d_keeps_x_and_y() {
    let p = parse_file("deeplabcut-format-examples/video_3d_vid1_DLC_3D.csv", None);
    assert!(
        p.warnings.iter().any(|w| w.contains("z coordinates")),
        "{:?}",
        p.warnings
    );
    let t = tracks(&p);
    assert_eq!(names(t), ["bodypart1", "bodypart2", "bodypart3", "objectA"]);
    assert_eq!(t.frames(), 12);
    let bp1 = t.point("bodypart1").unwrap();
    assert_eq!(bp1.x_px[0], 2.428954545490816);
    assert_eq!(bp1.y_px[0], -5.039327452337184);
    assert!(bp1.likelihood.is_none());
}

#[test]
fn sleap_analysis_csv() {
    let p = parse_file(
        "sleap-format-examples/minimal_instance.000_centered_pair_low_quality.analysis.csv",
        None,
    );
    assert_eq!(p.layout, Layout::Sleap);
    assert_eq!(p.individuals, [""]);
    assert_eq!(p.individual.as_deref(), Some(""));
    let t = tracks(&p);
    assert_eq!(names(t), ["A", "B"]);
    assert_eq!(t.frame_index, [0.0]);
    let a = t.point("A").unwrap();
    assert_eq!(a.x_px, [205.9300539013689]);
    assert_eq!(a.y_px, [187.88964024221963]);
    assert_eq!(a.likelihood, Some(vec![1.0]), "user-labelled: empty score");
    assert_eq!(t.point("B").unwrap().x_px, [278.63521449272383]);
}

#[test]
fn maudlc_ragged_row() {
    let rel = "sleap-format-examples/maudlc_testdata_v2.csv";
    let p = parse_file(rel, None);
    assert_eq!(p.individuals, ["Animal1", "Animal2"]);
    assert!(
        p.warnings.iter().any(|w| w.starts_with("line 7:")),
        "{:?}",
        p.warnings
    );
    let t = tracks(&p);
    assert_eq!(t.frame_index, [0.0, 1.0, 2.0, 3.0]);
    assert_eq!(names(t), ["A", "B", "C", "D", "E"]);
    let a = t.point("A").unwrap();
    assert_eq!(a.x_px[0], 0.0);
    assert!(a.x_px[2].is_nan(), "the ragged row is all missing");
    assert!(t.point("E").unwrap().y_px[2].is_nan());
    assert_eq!(t.point("D").unwrap().x_px[3], 32.0);

    let p = parse_file(rel, Some("Animal2"));
    assert_eq!(tracks(&p).point("A").unwrap().x_px[0], 6.0);
}

#[test]
fn every_example_file_parses() {
    for dir in [
        "deeplabcut-format-examples",
        "sleap-format-examples",
        "niknejad-dlc-horse",
    ] {
        let entries = std::fs::read_dir(format!("{DATA}/{dir}")).expect("tests/fixtures/data");
        let mut n = 0;
        for entry in entries {
            let path = entry.unwrap().path();
            if path.extension().and_then(|e| e.to_str()) != Some("csv") {
                continue;
            }
            let text = std::fs::read_to_string(&path).unwrap();
            let p = parse(&text, &ParseOptions::default())
                .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            assert!(tracks(&p).frames() > 0);
            n += 1;
        }
        assert!(n >= 2, "{dir}");
    }
}

#[test]
fn crlf_semicolon_and_bom_variants_of_a_real_file() {
    let text = read("niknejad-dlc-horse/20210201_rico_walk_0_1612214095930.csv");
    let plain = parse(&text, &ParseOptions::default()).unwrap();
    let variant = format!(
        "\u{feff}{}",
        text.replace(',', ";")
            .replace('.', ",")
            .replace('\n', "\r\n")
    );
    let other = parse(&variant, &ParseOptions::default()).unwrap();
    assert_eq!(tracks(&plain), tracks(&other));
}

#[test]
fn cropped_real_file_errors_are_positioned() {
    let text = read("niknejad-dlc-horse/20210201_rico_walk_0_1612214095930.csv");
    let mut lines: Vec<String> = text.lines().take(6).map(str::to_owned).collect();
    // Replace the first value of data row 2 (line 5) with text.
    let fields: Vec<&str> = lines[4].split(',').collect();
    let mut broken: Vec<String> = fields.iter().map(|s| s.to_string()).collect();
    broken[1] = "oops".into();
    lines[4] = broken.join(",");
    let e = parse(&lines.join("\n"), &ParseOptions::default())
        .unwrap_err()
        .to_string();
    assert_eq!(
        e,
        "line 5, column 2: not a number: \"oops\" (column \"Nostril x\")"
    );
}

/// Every copy matches the SHA-256 its README lists, and every CSV there is listed: the copies
/// are redistributed on the condition that they stay unchanged.
#[test]
fn fixtures_match_their_checksums() {
    use sha2::{Digest, Sha256};
    let readme = read("README.md");
    let mut listed = 0;
    for dir in [
        "deeplabcut-format-examples",
        "sleap-format-examples",
        "niknejad-dlc-horse",
    ] {
        for entry in std::fs::read_dir(format!("{DATA}/{dir}")).expect("tests/fixtures/data") {
            let path = entry.unwrap().path();
            let name = path.file_name().unwrap().to_str().unwrap().to_owned();
            let digest = Sha256::digest(std::fs::read(&path).unwrap());
            let hex: String = digest.iter().map(|b| format!("{b:02x}")).collect();
            let row = readme
                .lines()
                .find(|l| l.starts_with(&format!("| `{name}`")))
                .unwrap_or_else(|| panic!("{dir}/{name} is not listed in the README"));
            assert!(
                row.contains(&hex),
                "{dir}/{name} changed: its SHA-256 is {hex}"
            );
            listed += 1;
        }
    }
    assert_eq!(listed, 12);
    // The page's demo is the same clip as the fixture.
    let demo = gaitwave_fixtures::demo_path();
    assert_eq!(
        std::fs::read(demo).unwrap(),
        std::fs::read(format!(
            "{DATA}/niknejad-dlc-horse/20210201_JONES_WALK_12_1612185743461.csv"
        ))
        .unwrap()
    );
}
