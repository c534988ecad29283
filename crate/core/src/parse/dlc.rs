//! DeepLabCut CSV: `scorer` / (`individuals`) / `bodyparts` / `coords` header rows.
//!
//! The index is the first one or three columns (a frame number, an image path
//! `labeled-data/<video>/img005.png`, or `labeled-data`, `<video>`, `img05.png`); the header
//! rows are padded with empty cells over it. An image index gives the frame number of the
//! image name's last run of digits, and rows are then sorted by it. Coordinates are `x`, `y`
//! and optionally `likelihood`; a `z` (3-D triangulation) is dropped with a warning.
//!
//! In a multi-animal file the chosen individual's bodyparts are taken together with the
//! bodyparts of the individual `single` (unique bodyparts). [`Parsed::individuals`] lists the
//! animals, leaving out `single`; a file with only `single` lists that.

use std::collections::HashMap;

use super::columns::{check_row_widths, choose_individual, plain_name};
use super::message::{col_number, shorten};
use super::number::{is_missing, read_columns, Numbers};
use super::tokenize::{Row, Table};
use super::{Content, Layout, ParseOptions, Parsed};
use crate::error::{Error, Result};
use crate::track::{PointTrack, Tracks};

/// The individual whose bodyparts are shared by every animal (DLC's unique bodyparts).
const SINGLE: &str = "single";

/// One (individual, bodypart) and the columns of its coordinates.
#[derive(Debug, Default)]
struct Part {
    individual: String,
    bodypart: String,
    x: Option<usize>,
    y: Option<usize>,
    likelihood: Option<usize>,
    z: Option<usize>,
}

/// The header rows, found by their first cell.
struct Header<'a> {
    individuals: Option<&'a Row<'a>>,
    bodyparts: &'a Row<'a>,
    coords: &'a Row<'a>,
    /// Rows before the data, besides the `scorer` row.
    len: usize,
}

fn find_header<'a>(table: &'a Table<'a>) -> Result<Header<'a>> {
    let scorer = table.header();
    let mut individuals = None;
    let mut bodyparts = None;
    let mut coords = None;
    let mut len = 0;
    for row in table.rows.iter().take(3) {
        let slot = match row.get(0).to_ascii_lowercase().as_str() {
            "individuals" => &mut individuals,
            "bodyparts" => &mut bodyparts,
            "coords" => &mut coords,
            _ => break,
        };
        if slot.is_some() {
            return Err(Error::parse(
                row.line,
                Some(1),
                "a second header row of this name",
            ));
        }
        *slot = Some(row);
        len += 1;
    }
    let missing = |what: &str| {
        Error::parse(
            scorer.line.saturating_add(1),
            Some(1),
            format!(
                "a DeepLabCut file (first cell \"scorer\") needs a \"{what}\" header row \
                 after \"scorer\""
            ),
        )
    };
    let bodyparts = bodyparts.ok_or_else(|| missing("bodyparts"))?;
    let coords = coords.ok_or_else(|| missing("coords"))?;
    Ok(Header {
        individuals,
        bodyparts,
        coords,
        len,
    })
}

/// Reads a DeepLabCut CSV.
pub(crate) fn read(table: &Table, options: &ParseOptions) -> Result<Parsed> {
    let mut warnings = Vec::new();
    let header = find_header(table)?;
    let width = header.coords.fields.len();
    let index_width = (1..width)
        .find(|&j| !header.coords.get(j).is_empty())
        .ok_or_else(|| {
            Error::parse(
                header.coords.line,
                None,
                "the \"coords\" row names no coordinate (x, y, likelihood)",
            )
        })?;

    let parts = read_parts(&header, index_width, width)?;

    let mut data_start = header.len;
    // pandas may write the index's name on a row of its own: a label and empty cells.
    if let Some(row) = table.rows.get(data_start) {
        let rest_empty = row.fields.iter().skip(index_width).all(|c| c.is_empty());
        let index_has_digit = row
            .fields
            .iter()
            .take(index_width)
            .any(|c| c.chars().any(|ch| ch.is_ascii_digit()));
        if rest_empty && !index_has_digit && !row.get(0).is_empty() {
            warnings.push(format!(
                "line {}: skipped the row \"{}\", read as the index's name",
                row.line,
                shorten(row.get(0), 40)
            ));
            data_start += 1;
        }
    }
    let data = table.rows.get(data_start..).unwrap_or(&[]);
    check_row_widths(data, width, &mut warnings)?;

    // Which individual, and which parts go with it.
    let mut animals: Vec<String> = Vec::new();
    let mut has_single = false;
    if header.individuals.is_some() {
        for p in &parts {
            if p.individual == SINGLE {
                has_single = true;
            } else if !animals.contains(&p.individual) {
                animals.push(p.individual.clone());
            }
        }
    }
    let wanted = options.individual.as_deref();
    let (individuals, chosen) = if header.individuals.is_none() {
        if let Some(w) = wanted {
            warnings.push(format!(
                "the file names no individuals; the individual \"{}\" was ignored",
                shorten(w, 200)
            ));
        }
        (Vec::new(), None)
    } else if animals.is_empty() || (wanted == Some(SINGLE) && has_single) {
        let list = if animals.is_empty() {
            vec![SINGLE.to_owned()]
        } else {
            animals
        };
        (list, Some(SINGLE.to_owned()))
    } else {
        let i = choose_individual(&animals, wanted, plain_name)?;
        let name = animals.get(i).cloned();
        (animals, name)
    };
    let taken: Vec<&Part> = parts
        .iter()
        .filter(|p| match &chosen {
            None => true,
            Some(c) => p.individual == *c || p.individual == SINGLE,
        })
        .collect();
    if taken.is_empty() {
        return Err(Error::layout("the file has no bodypart columns"));
    }

    let z_count = taken.iter().filter(|p| p.z.is_some()).count();
    if z_count > 0 {
        warnings.push(format!(
            "the file has z coordinates (3-D) for {z_count} bodyparts; only x and y are read"
        ));
    }

    // Frame numbers, and the order of the rows.
    let numbers = Numbers::of(table);
    let mut frames = Vec::with_capacity(data.len());
    let mut from_images = false;
    for row in data {
        let (frame, image) = frame_of(row, index_width, numbers)?;
        from_images |= image;
        frames.push(frame);
    }
    let mut order: Vec<usize> = (0..data.len()).collect();
    if from_images {
        order = crate::sort::order_by(&frames);
        if order.windows(2).any(|w| w[0] > w[1]) {
            warnings.push(
                "the rows were not in frame order; they were sorted by the frame number \
                 in the image names"
                    .to_owned(),
            );
        }
    }
    let frame_index: Vec<f64> = order
        .iter()
        .filter_map(|&i| frames.get(i).copied())
        .collect();
    let duplicates = frame_index.windows(2).filter(|w| w[0] == w[1]).count();
    if from_images && duplicates > 0 {
        warnings.push(format!(
            "{duplicates} frame numbers appear more than once (images of several videos?)"
        ));
    }
    let rows: Vec<&Row> = order.iter().filter_map(|&i| data.get(i)).collect();

    // Every column taken in one pass over the rows (a row's cells lie together in memory,
    // where a column's are spread over the whole table): most files have no bad cell. With
    // one, the column-by-column reading below names the first problem as it always has.
    let columns: Option<Vec<usize>> = taken
        .iter()
        .map(|p| Some([p.x?, p.y?]).map(|xy| xy.into_iter().chain(p.likelihood)))
        .collect::<Option<Vec<_>>>()
        .map(|parts| parts.into_iter().flatten().collect());
    if let Some(mut read) = columns.and_then(|cols| read_columns(&rows, &cols, numbers)) {
        let mut next = || read.next().unwrap_or_default();
        let points: Vec<PointTrack> = taken
            .iter()
            .map(|part| PointTrack {
                name: part.bodypart.clone(),
                x_px: next(),
                y_px: next(),
                likelihood: part.likelihood.map(|_| next()),
            })
            .collect();
        return finish(points, frame_index, individuals, chosen, warnings);
    }
    let mut points = Vec::with_capacity(taken.len());
    for part in taken {
        let label = |coord: &str| {
            if chosen.is_some() {
                format!("{} {} {coord}", part.individual, part.bodypart)
            } else {
                format!("{} {coord}", part.bodypart)
            }
        };
        let read_col = |col: usize, coord: &str| -> Result<Vec<f64>> {
            let name = label(coord);
            rows.iter().map(|r| numbers.cell(r, col, &name)).collect()
        };
        let (Some(x), Some(y)) = (part.x, part.y) else {
            let has = if part.x.is_some() { "x" } else { "y" };
            let lacks = if part.x.is_some() { "y" } else { "x" };
            return Err(Error::track(
                shorten(&part.bodypart, 200),
                format!("has an {has} column but no {lacks} column"),
            ));
        };
        points.push(PointTrack {
            name: part.bodypart.clone(),
            x_px: read_col(x, "x")?,
            y_px: read_col(y, "y")?,
            likelihood: match part.likelihood {
                Some(c) => Some(read_col(c, "likelihood")?),
                None => None,
            },
        });
    }
    finish(points, frame_index, individuals, chosen, warnings)
}

/// The parsed file from the points read.
fn finish(
    points: Vec<PointTrack>,
    frame_index: Vec<f64>,
    individuals: Vec<String>,
    chosen: Option<String>,
    warnings: Vec<String>,
) -> Result<Parsed> {
    for (i, p) in points.iter().enumerate() {
        if points.iter().take(i).any(|q| q.name == p.name) {
            return Err(Error::track(
                shorten(&p.name, 200),
                "appears twice among the bodyparts taken (the individual's and `single`'s)",
            ));
        }
    }
    let tracks = Tracks::new(frame_index, None, points)?;
    Ok(Parsed {
        layout: Layout::DeepLabCut,
        content: Content::Tracks(tracks),
        individuals,
        individual: chosen,
        warnings,
    })
}

/// The (individual, bodypart) groups of the columns after the index, in file order.
fn read_parts(header: &Header<'_>, index_width: usize, width: usize) -> Result<Vec<Part>> {
    let mut parts: Vec<Part> = Vec::new();
    let mut lookup: HashMap<(String, String), usize> = HashMap::new();
    for j in index_width..width {
        let individual = header.individuals.map(|r| r.get(j)).unwrap_or("");
        let bodypart = header.bodyparts.get(j);
        if bodypart.is_empty() {
            return Err(Error::parse(
                header.bodyparts.line,
                Some(col_number(j)),
                "the column has no bodypart name",
            ));
        }
        if header.individuals.is_some() && individual.is_empty() {
            if let Some(r) = header.individuals {
                return Err(Error::parse(
                    r.line,
                    Some(col_number(j)),
                    "the column has no individual name",
                ));
            }
        }
        let key = (individual.to_owned(), bodypart.to_owned());
        let next = parts.len();
        let i = *lookup.entry(key).or_insert(next);
        if i == next {
            parts.push(Part {
                individual: individual.to_owned(),
                bodypart: bodypart.to_owned(),
                ..Part::default()
            });
        }
        let Some(part) = parts.get_mut(i) else {
            continue;
        };
        let coord = header.coords.get(j);
        let slot = match coord.to_ascii_lowercase().as_str() {
            "x" => &mut part.x,
            "y" => &mut part.y,
            "likelihood" => &mut part.likelihood,
            "z" => &mut part.z,
            _ => {
                return Err(Error::parse(
                    header.coords.line,
                    Some(col_number(j)),
                    format!(
                        "unknown coordinate \"{}\" (expected x, y, z or likelihood)",
                        shorten(coord, 40)
                    ),
                ))
            }
        };
        if slot.is_some() {
            let who = if individual.is_empty() {
                String::new()
            } else {
                format!(" of individual \"{}\"", shorten(individual, 200))
            };
            return Err(Error::parse(
                header.coords.line,
                Some(col_number(j)),
                format!(
                    "bodypart \"{}\"{who} has a second \"{}\" column",
                    shorten(bodypart, 200),
                    shorten(coord, 40)
                ),
            ));
        }
        *slot = Some(j);
    }
    Ok(parts)
}

/// A row's frame number, and whether it came from an image name.
fn frame_of(row: &Row, index_width: usize, numbers: Numbers) -> Result<(f64, bool)> {
    let col = index_width.saturating_sub(1);
    let cell = row.get(col);
    if is_missing(cell) {
        return Err(Error::parse(
            row.line,
            Some(col_number(col)),
            "the row has no index (frame number or image name)",
        ));
    }
    if let Ok(v) = numbers.cell(row, col, "index") {
        return Ok((v, false));
    }
    match frame_from_image(cell) {
        Some(f) => Ok((f, true)),
        None => Err(Error::parse(
            row.line,
            Some(col_number(col)),
            format!(
                "cannot read a frame number from the index \"{}\" (expected a number or an \
                 image name like img005.png)",
                shorten(cell, 40)
            ),
        )),
    }
}

/// The frame number in an image path: the last run of digits of the file name's stem.
fn frame_from_image(path: &str) -> Option<f64> {
    let name = path.rsplit(['/', '\\']).next().unwrap_or(path);
    let stem = match name.rfind('.') {
        Some(dot) if dot > 0 => name.get(..dot).unwrap_or(name),
        _ => name,
    };
    let digits: String = stem
        .chars()
        .rev()
        .skip_while(|c| !c.is_ascii_digit())
        .take_while(char::is_ascii_digit)
        .collect::<Vec<char>>()
        .into_iter()
        .rev()
        .collect();
    // 15 digits stay exact in an f64.
    let digits = digits.trim_start_matches('0');
    if digits.len() > 15 {
        return None;
    }
    if digits.is_empty() {
        return stem.contains('0').then_some(0.0);
    }
    digits.parse::<u64>().ok().map(|v| v as f64)
}

#[cfg(test)]
mod tests {
    use super::super::{parse, Content, Layout, ParseOptions, Parsed};
    use super::frame_from_image;

    fn read(text: &str) -> Parsed {
        parse(text, &ParseOptions::default()).unwrap()
    }

    fn read_as(text: &str, who: &str) -> crate::Result<Parsed> {
        parse(
            text,
            &ParseOptions {
                individual: Some(who.into()),
            },
        )
    }

    fn tracks(p: &Parsed) -> &crate::track::Tracks {
        match &p.content {
            Content::Tracks(t) => t,
            Content::Signals(_) => panic!("signals"),
        }
    }

    const SINGLE: &str = "scorer,S,S,S,S,S,S\n\
        bodyparts,nose,nose,nose,tail,tail,tail\n\
        coords,x,y,likelihood,x,y,likelihood\n\
        0,1.5,2.5,0.9,3,4,0.8\n\
        1,,,,5,6,0.7\n";

    #[test]
    fn reads_a_single_animal_file() {
        let p = read(SINGLE);
        assert_eq!(p.layout, Layout::DeepLabCut);
        assert!(p.individuals.is_empty());
        assert_eq!(p.individual, None);
        let t = tracks(&p);
        assert_eq!(t.frame_index, vec![0.0, 1.0]);
        let nose = t.point("nose").unwrap();
        assert_eq!(nose.x_px[0], 1.5);
        assert!(nose.x_px[1].is_nan());
        assert_eq!(t.point("tail").unwrap().likelihood, Some(vec![0.8, 0.7]));
        assert!(p.warnings.is_empty(), "{:?}", p.warnings);
    }

    #[test]
    fn reads_semicolons_with_decimal_commas_and_crlf() {
        let text = SINGLE
            .replace(',', ";")
            .replace('.', ",")
            .replace('\n', "\r\n");
        let p = read(&text);
        let t = tracks(&p);
        assert_eq!(t.point("nose").unwrap().x_px[0], 1.5);
        assert_eq!(t.point("tail").unwrap().likelihood, Some(vec![0.8, 0.7]));
    }

    #[test]
    fn reads_tabs() {
        let p = read(&SINGLE.replace(',', "\t"));
        assert_eq!(tracks(&p).point("nose").unwrap().y_px[0], 2.5);
    }

    #[test]
    fn bad_cell_names_bodypart_and_coord() {
        let text = SINGLE.replace("3,4,0.8", "3,abc,0.8");
        let e = parse(&text, &ParseOptions::default()).unwrap_err();
        assert_eq!(
            e.to_string(),
            "line 4, column 6: not a number: \"abc\" (column \"tail y\")"
        );
    }

    #[test]
    fn long_and_short_rows() {
        let long = format!("{SINGLE}2,1,2,3,4,5,6,7\n");
        let e = parse(&long, &ParseOptions::default()).unwrap_err();
        assert!(
            e.to_string().starts_with("line 6: the row has 8 fields"),
            "{e}"
        );
        let short = format!("{SINGLE}2,1,2\n");
        let p = read(&short);
        assert!(
            p.warnings.iter().any(|w| w.starts_with("line 6:")),
            "{:?}",
            p.warnings
        );
        assert!(tracks(&p).point("tail").unwrap().x_px[2].is_nan());
    }

    const MULTI: &str = "scorer,,,S,S,S,S,S,S,S,S\n\
        individuals,,,mouse1,mouse1,mouse2,mouse2,single,single,mouse1,mouse1\n\
        bodyparts,,,nose,nose,nose,nose,corner,corner,tail,tail\n\
        coords,,,x,y,x,y,x,y,x,y\n\
        labeled-data,vid,img10.png,1,2,3,4,5,6,7,8\n\
        labeled-data,vid,img02.png,11,12,13,14,15,16,17,18\n";

    #[test]
    fn multi_animal_takes_an_individual_and_single() {
        let p = read(MULTI);
        assert_eq!(p.individuals, vec!["mouse1", "mouse2"]);
        assert_eq!(p.individual.as_deref(), Some("mouse1"));
        let t = tracks(&p);
        assert_eq!(t.frame_index, vec![2.0, 10.0]);
        let names: Vec<&str> = t.points.iter().map(|p| p.name.as_str()).collect();
        assert_eq!(names, vec!["nose", "corner", "tail"]);
        assert_eq!(t.point("nose").unwrap().x_px, vec![11.0, 1.0]);
        assert!(t.point("nose").unwrap().likelihood.is_none());
        assert!(
            p.warnings.iter().any(|w| w.contains("sorted")),
            "{:?}",
            p.warnings
        );

        let p = read_as(MULTI, "mouse2").unwrap();
        let t = tracks(&p);
        assert_eq!(t.point("nose").unwrap().x_px, vec![13.0, 3.0]);
        assert!(t.point("tail").is_none());
        assert!(t.point("corner").is_some());
    }

    #[test]
    fn unknown_individual_lists_the_names() {
        let e = read_as(MULTI, "rat").unwrap_err().to_string();
        assert!(
            e.contains("\"rat\"") && e.contains("\"mouse1\", \"mouse2\""),
            "{e}"
        );
    }

    #[test]
    fn one_column_image_index() {
        let text = "scorer,S,S\nbodyparts,a,a\ncoords,x,y\n\
            labeled-data/v/img020.png,1,2\nlabeled-data/v/img005.png,3,4\n";
        let p = read(text);
        assert_eq!(tracks(&p).frame_index, vec![5.0, 20.0]);
        assert_eq!(tracks(&p).point("a").unwrap().y_px, vec![4.0, 2.0]);
    }

    #[test]
    fn three_d_drops_z() {
        let text = "scorer,S,S,S\nbodyparts,a,a,a\ncoords,x,y,z\n0,1,2,3\n";
        let p = read(text);
        assert!(p.warnings.iter().any(|w| w.contains("z")));
        assert_eq!(tracks(&p).point("a").unwrap().x_px, vec![1.0]);
    }

    #[test]
    fn header_errors() {
        let e = |t: &str| parse(t, &ParseOptions::default()).unwrap_err().to_string();
        assert!(e("scorer,S\ncoords,x\n0,1\n").contains("\"bodyparts\""));
        assert!(e("scorer,S,S\nbodyparts,a,a\ncoords,x,w\n0,1,2\n")
            .starts_with("line 3, column 3: unknown coordinate \"w\""));
        assert!(e("scorer,S,S\nbodyparts,a,a\ncoords,x,x\n0,1,2\n").contains("second \"x\""));
        assert!(e("scorer,S,S\nbodyparts,a,b\ncoords,x,y\n0,1,2\n").contains("no y column"));
        assert!(e("scorer,S,S\nbodyparts,a,a\ncoords,x,y\n").contains("no data rows"));
        assert!(e("scorer,S,S\nbodyparts,a,a\ncoords,x,y\nfoo,1,2\n")
            .starts_with("line 4, column 1: cannot read a frame number"));
    }

    #[test]
    fn bodypart_in_individual_and_single_is_an_error() {
        let text = "scorer,,,S,S,S,S\nindividuals,,,m,m,single,single\n\
            bodyparts,,,nose,nose,nose,nose\ncoords,,,x,y,x,y\nl,v,img1.png,1,2,3,4\n";
        let e = parse(text, &ParseOptions::default())
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("track \"nose\": appears twice"), "{e}");
    }

    #[test]
    fn image_names_give_frames() {
        assert_eq!(frame_from_image("labeled-data/v/img005.png"), Some(5.0));
        assert_eq!(frame_from_image("img26.png"), Some(26.0));
        assert_eq!(frame_from_image("C:\\x\\frame_2_0031.jpg"), Some(31.0));
        assert_eq!(frame_from_image("img000.png"), Some(0.0));
        assert_eq!(frame_from_image("image.png"), None);
        assert_eq!(frame_from_image("img99999999999999999999.png"), None);
    }
}
