//! Packages the FMUs: builds the FMU binary (a nested release build of this crate's library, in
//! its own target directory), asks it for each variant's modelDescription.xml, and zips both into
//! `fmu/<modelIdentifier>.fmu`. Adds the win64 DLL when the x86_64-pc-windows-gnu target and the
//! mingw-w64 linker are installed.
//!
//! The linux64 binary is linked against glibc 2.17 (the manylinux2014 floor: RHEL 7 and later)
//! with cargo-zigbuild and zig, both from PyPI into `.venv` (scripts/setup.sh installs them), so it
//! loads on the older distributions that simulation tools run on. Without them the binary is built
//! by plain cargo against the build machine's glibc, with a warning.

use std::env;
use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

const WIN_TARGET: &str = "x86_64-pc-windows-gnu";
const MINGW_GCC: &str = "x86_64-w64-mingw32-gcc";
/// The linux64 target with the glibc version to link against (cargo-zigbuild's suffix).
const LINUX_TARGET: &str = "x86_64-unknown-linux-gnu";
const GLIBC_FLOOR: &str = "2.17";

fn main() {
    for p in ["src", "presets", "build.rs", "Cargo.toml", "Cargo.lock"] {
        println!("cargo:rerun-if-changed={p}");
    }
    println!("cargo:rerun-if-env-changed=EHA_FMU_NESTED");
    println!("cargo:rerun-if-env-changed=EHA_SKIP_FMU");
    println!("cargo:rerun-if-env-changed=EHA_PLAIN_LINUX_BUILD");
    // The nested build compiles this same crate: it must not package again.
    if env::var_os("EHA_FMU_NESTED").is_some() {
        return;
    }
    if env::var_os("EHA_SKIP_FMU").is_some() {
        // `eha build` then has no binaries to package, and says so.
        let out_dir = PathBuf::from(env::var("OUT_DIR").expect("cargo sets OUT_DIR"));
        let empty = out_dir.join("no-fmu-binary");
        fs::write(&empty, b"").expect("OUT_DIR is writable");
        println!("cargo:rustc-env=EHA_FMU_LINUX64={}", empty.display());
        println!("cargo:rustc-env=EHA_FMU_WIN64={}", empty.display());
        return;
    }
    let root = PathBuf::from(env::var("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR"));
    if let Err(e) = package(&root) {
        // A failed packaging must fail the build loudly, not leave stale FMUs behind.
        panic!("packaging the FMUs failed: {e}");
    }
}

/// How the nested build is run: plain cargo, or cargo-zigbuild (with the PATH that finds the
/// Python whose ziglang package provides zig).
enum Builder {
    Cargo,
    Zig { program: PathBuf, path: std::ffi::OsString },
}

/// cargo-zigbuild and zig from `.venv`, if both are there and work.
fn zig_builder(root: &Path) -> Result<Builder, String> {
    let bin = root.join(".venv").join("bin");
    let program = bin.join("cargo-zigbuild");
    if !program.is_file() {
        return Err(format!("{} is missing", program.display()));
    }
    // cargo-zigbuild runs `python3 -m ziglang` when no zig is on PATH: the venv's python first.
    let mut dirs = vec![bin.clone()];
    dirs.extend(env::split_paths(&env::var_os("PATH").unwrap_or_default()));
    let path = env::join_paths(dirs).map_err(|e| e.to_string())?;
    let zig = Command::new(bin.join("python3")).args(["-m", "ziglang", "version"]).output();
    match zig {
        Ok(out) if out.status.success() => Ok(Builder::Zig { program, path }),
        _ => Err(format!("{} -m ziglang does not run (pip package ziglang)", bin.join("python3").display())),
    }
}

fn nested_cargo(
    root: &Path,
    target_dir: &Path,
    args: &[&str],
    envs: &[(&str, String)],
) -> Result<(), String> {
    nested_build(&Builder::Cargo, root, target_dir, args, envs)
}

fn nested_build(
    builder: &Builder,
    root: &Path,
    target_dir: &Path,
    args: &[&str],
    envs: &[(&str, String)],
) -> Result<(), String> {
    let cargo = env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut cmd = match builder {
        Builder::Cargo => Command::new(&cargo),
        Builder::Zig { program, path } => {
            let mut c = Command::new(program);
            c.env("PATH", path).env("CARGO", &cargo);
            c
        }
    };
    cmd.current_dir(root)
        .arg(match builder {
            Builder::Cargo => "build",
            Builder::Zig { .. } => "zigbuild",
        })
        .args(["--release", "--no-default-features", "--target-dir"])
        .arg(target_dir)
        .args(args)
        .env("EHA_FMU_NESTED", "1");
    // Variables the outer cargo sets for this build script would misdirect the inner build.
    for v in [
        "CARGO_TARGET_DIR",
        "RUSTFLAGS",
        "CARGO_ENCODED_RUSTFLAGS",
        "CARGO_BUILD_TARGET",
        "TARGET",
        "HOST",
        "PROFILE",
        "OUT_DIR",
        "OPT_LEVEL",
        "DEBUG",
        "NUM_JOBS",
    ] {
        cmd.env_remove(v);
    }
    for (k, v) in envs {
        cmd.env(k, v);
    }
    let status = cmd.status().map_err(|e| format!("cannot run cargo: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("nested build `{:?}` failed ({status})", cmd))
    }
}

fn on_path(program: &str) -> bool {
    Command::new(program).arg("--version").output().map(|o| o.status.success()).unwrap_or(false)
}

fn windows_target_installed() -> bool {
    let rustc = env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
    let Ok(out) = Command::new(rustc).args(["--print", "sysroot"]).output() else {
        return false;
    };
    let sysroot = String::from_utf8_lossy(&out.stdout).trim().to_string();
    Path::new(&sysroot).join("lib/rustlib").join(WIN_TARGET).join("lib").is_dir()
}

fn package(root: &Path) -> Result<(), String> {
    let target_dir = root.join("target").join("fmu-build");
    let zig = if env::var_os("EHA_PLAIN_LINUX_BUILD").is_some() {
        Err("EHA_PLAIN_LINUX_BUILD is set".to_string())
    } else {
        zig_builder(root)
    };
    let release = match zig {
        Ok(builder) => {
            let target = format!("{LINUX_TARGET}.{GLIBC_FLOOR}");
            // With an explicit --target, bindgen (fmi-sys) finds no system headers (stddef.h,
            // stdlib.h): the host's (the bindings are the FMI types, the same for any glibc).
            let include = Command::new("cc")
                .arg("-print-file-name=include")
                .output()
                .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
                .unwrap_or_default();
            nested_build(
                &builder,
                root,
                &target_dir,
                &["--lib", "--bin", "eha-model-description", "--target", &target],
                &[(
                    "BINDGEN_EXTRA_CLANG_ARGS_x86_64-unknown-linux-gnu",
                    format!("-I{include} -I/usr/include/x86_64-linux-gnu -I/usr/include"),
                )],
            )?;
            target_dir.join(LINUX_TARGET).join("release")
        }
        Err(why) => {
            println!("cargo:warning=linux64 binary built against this machine's glibc, not glibc {GLIBC_FLOOR}: {why} (scripts/setup.sh installs cargo-zigbuild and ziglang into .venv)");
            nested_cargo(root, &target_dir, &["--lib", "--bin", "eha-model-description"], &[])?;
            target_dir.join("release")
        }
    };
    let so = release.join("libeha.so");
    let generator = release.join("eha-model-description");

    let dll = if windows_target_installed() && on_path(MINGW_GCC) {
        // bindgen (for fmi-sys) needs the compiler's own headers for the Windows target.
        let include = Command::new(MINGW_GCC)
            .arg("-print-file-name=include")
            .output()
            .map_err(|e| format!("{MINGW_GCC}: {e}"))?;
        let include = String::from_utf8_lossy(&include.stdout).trim().to_string();
        nested_cargo(
            root,
            &target_dir,
            &["--lib", "--target", WIN_TARGET],
            &[
                ("CARGO_TARGET_X86_64_PC_WINDOWS_GNU_LINKER", MINGW_GCC.to_string()),
                ("BINDGEN_EXTRA_CLANG_ARGS_x86_64_pc_windows_gnu", format!("-I{include}")),
            ],
        )?;
        Some(target_dir.join(WIN_TARGET).join("release").join("eha.dll"))
    } else {
        println!("cargo:warning=win64 binary skipped: needs `rustup target add {WIN_TARGET}` and Debian's gcc-mingw-w64-x86-64");
        None
    };

    let list = Command::new(&generator)
        .arg("--list")
        .output()
        .map_err(|e| format!("{}: {e}", generator.display()))?;
    let ids: Vec<String> = String::from_utf8_lossy(&list.stdout).lines().map(str::to_owned).collect();
    let md_dir = root.join("modelDescription");
    let fmu_dir = root.join("fmu");
    fs::create_dir_all(&md_dir).map_err(|e| e.to_string())?;
    fs::create_dir_all(&fmu_dir).map_err(|e| e.to_string())?;
    let so_bytes = fs::read(&so).map_err(|e| format!("{}: {e}", so.display()))?;
    let dll_bytes = match &dll {
        Some(p) => Some(fs::read(p).map_err(|e| format!("{}: {e}", p.display()))?),
        None => None,
    };
    // The built-in variants, then every preset description: the same binary, with the preset
    // as resources/plant.toml.
    let mut models: Vec<(Vec<String>, Option<Vec<u8>>)> =
        ids.into_iter().map(|id| (vec![id], None)).collect();
    let mut presets: Vec<PathBuf> = fs::read_dir(root.join("presets"))
        .map_err(|e| format!("presets/: {e}"))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    presets.sort();
    for p in presets {
        let bytes = fs::read(&p).map_err(|e| format!("{}: {e}", p.display()))?;
        models.push((vec!["--plant".into(), p.display().to_string()], Some(bytes)));
    }
    for (args, plant) in models {
        let out = Command::new(&generator).args(&args).output().map_err(|e| e.to_string())?;
        if !out.status.success() {
            return Err(format!(
                "model description of {}: {}",
                args.join(" "),
                String::from_utf8_lossy(&out.stderr)
            ));
        }
        let xml = out.stdout;
        let id = model_identifier(&xml).ok_or_else(|| format!("{}: no modelIdentifier", args.join(" ")))?;
        write_atomically(&md_dir.join(format!("{id}.xml")), &xml)?;
        let mut files: Vec<(String, &[u8])> =
            vec![("modelDescription.xml".into(), &xml), (format!("binaries/linux64/{id}.so"), &so_bytes)];
        if let Some(d) = &dll_bytes {
            files.push((format!("binaries/win64/{id}.dll"), d));
        }
        if let Some(p) = &plant {
            files.push(("resources/plant.toml".into(), p));
        }
        write_atomically(&fmu_dir.join(format!("{id}.fmu")), &zip(&files)?)?;
    }
    // For `eha build`, which packages the same binaries with a user's description.
    let out_dir = PathBuf::from(env::var("OUT_DIR").map_err(|e| e.to_string())?);
    let win = out_dir.join("eha-win64.dll");
    fs::write(&win, dll_bytes.as_deref().unwrap_or_default()).map_err(|e| e.to_string())?;
    println!("cargo:rustc-env=EHA_FMU_LINUX64={}", so.display());
    println!("cargo:rustc-env=EHA_FMU_WIN64={}", win.display());
    Ok(())
}

fn model_identifier(xml: &[u8]) -> Option<String> {
    let text = String::from_utf8_lossy(xml);
    let rest = text.split("modelIdentifier=\"").nth(1)?;
    Some(rest.split('"').next()?.to_string())
}

fn zip(files: &[(String, &[u8])]) -> Result<Vec<u8>, String> {
    let mut w = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    let options =
        zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    for (name, bytes) in files {
        w.start_file(name.as_str(), options).map_err(|e| e.to_string())?;
        w.write_all(bytes).map_err(|e| e.to_string())?;
    }
    Ok(w.finish().map_err(|e| e.to_string())?.into_inner())
}

/// Writes via a temporary file and a rename, so that a failure never leaves half a file.
fn write_atomically(path: &Path, bytes: &[u8]) -> Result<(), String> {
    let tmp = path.with_extension("partial");
    fs::write(&tmp, bytes).map_err(|e| format!("{}: {e}", tmp.display()))?;
    fs::rename(&tmp, path).map_err(|e| format!("{}: {e}", path.display()))
}
