//! FMU packager: `package_fmu --write-model-descriptions` regenerates modelDescription/<Id>.xml
//! and the FMU reference docs/fmus/<Id>.html; `package_fmu --out dist [--lib
//! target/release/libwearsim.so]` writes dist/<Id>.fmu for every FMU, with the reference as its
//! documentation/index.html (both refused when the checked-in copies are stale).

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use wearsim::cosim::{fmu_reference, model_description, FmuKind, FMUS};
use zip::write::SimpleFileOptions;

const LICENSE_MIT: &str = include_str!("../../LICENSE-MIT");
const LICENSE_APACHE: &str = include_str!("../../LICENSE-APACHE");

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn read(path: &Path) -> Result<Vec<u8>, String> {
    std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))
}

/// The generated files of an FMU: (path in the repository, contents).
fn generated(kind: &FmuKind, resource_json: &str) -> Result<[(PathBuf, String); 2], String> {
    let id = kind.model_identifier;
    Ok([
        (root().join("modelDescription").join(format!("{id}.xml")), model_description(kind, resource_json)?),
        (root().join("docs").join("fmus").join(format!("{id}.html")), fmu_reference(kind, resource_json)?),
    ])
}

fn write_model_descriptions() -> Result<(), String> {
    for kind in FMUS {
        let json = String::from_utf8(read(&root().join("resources").join(kind.resource_file))?).map_err(|e| e.to_string())?;
        for (path, text) in generated(kind, &json)? {
            std::fs::create_dir_all(path.parent().unwrap()).map_err(|e| e.to_string())?;
            std::fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))?;
            println!("wrote {}", path.display());
        }
    }
    Ok(())
}

fn package(out: &Path, lib: &Path) -> Result<(), String> {
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let binary = read(lib)?;
    for kind in FMUS {
        let id = kind.model_identifier;
        let resource = read(&root().join("resources").join(kind.resource_file))?;
        let [(xml_path, xml), (doc_path, doc)] = generated(kind, std::str::from_utf8(&resource).map_err(|e| e.to_string())?)?;
        for (checked_in, text) in [(&xml_path, &xml), (&doc_path, &doc)] {
            if read(checked_in)? != text.as_bytes() {
                return Err(format!("{} is stale: run `cargo run --bin package_fmu -- --write-model-descriptions`", checked_in.display()));
            }
        }
        let path = out.join(format!("{id}.fmu"));
        let file = std::fs::File::create(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        let mut zip = zip::ZipWriter::new(file);
        let opts = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
        let entries: Vec<(String, &[u8])> = vec![
            ("modelDescription.xml".into(), xml.as_bytes()),
            (format!("binaries/linux64/{id}.so"), &binary),
            (format!("resources/{}", kind.resource_file), &resource),
            ("documentation/index.html".into(), doc.as_bytes()),
            ("documentation/LICENSE-MIT".into(), LICENSE_MIT.as_bytes()),
            ("documentation/LICENSE-APACHE".into(), LICENSE_APACHE.as_bytes()),
        ];
        for (name, data) in entries {
            let o = if name.ends_with(".so") { opts.unix_permissions(0o755) } else { opts };
            zip.start_file(name.as_str(), o).map_err(|e| e.to_string())?;
            zip.write_all(data).map_err(|e| e.to_string())?;
        }
        zip.finish().map_err(|e| e.to_string())?;
        println!("wrote {}", path.display());
    }
    Ok(())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let value = |flag: &str| args.iter().position(|a| a == flag).and_then(|i| args.get(i + 1)).map(PathBuf::from);
    let result = if args.iter().any(|a| a == "--write-model-descriptions") {
        write_model_descriptions()
    } else {
        let out = value("--out").unwrap_or_else(|| root().join("dist"));
        let lib = value("--lib").unwrap_or_else(|| root().join("target/release/libwearsim.so"));
        package(&out, &lib)
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("package_fmu: {e}");
            ExitCode::FAILURE
        }
    }
}
