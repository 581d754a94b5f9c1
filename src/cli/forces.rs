//! `polygrasp forces`: contact forces that apply a wrench.

use super::fail::{in_file, Fail};
use super::output::emit_record;
use super::output::Text;
use super::scene_file::{load_scene, parse_wrench, SceneArgs};
use clap::Args;
use polygrasp::api::forces::{ForcesFound, ForcesPair, ForcesRecord};
use std::fmt::Write as _;
use std::process::ExitCode;

/// Flags of `forces`.
#[derive(Args)]
pub struct ForcesArgs {
    #[command(flatten)]
    pub scene: SceneArgs,
    /// The wrench the fingers must apply, FX,FY,MZ (moment about the center); to resist a
    /// disturbance D, give -D.
    #[arg(long, value_name = "FX,FY,MZ", allow_hyphen_values = true)]
    pub wrench: String,
}

/// Runs `forces`.
pub fn run(a: ForcesArgs) -> Result<ExitCode, Fail> {
    let w = parse_wrench(&a.wrench)?;
    let scene = load_scene(&a.scene)?;
    let record = polygrasp::api::forces::forces(&scene, w)
        .map_err(|e| in_file(&e, &a.scene.scene.display().to_string()))?;
    emit_record(a.scene.json, &record)?;
    Ok(if record.found() {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

impl Text for ForcesRecord {
    fn text(&self) -> String {
        match self {
            ForcesRecord::Found(f) => f.text(),
            ForcesRecord::None(n) => format!("no forces: {}\n", n.reason),
        }
    }
}

impl Text for ForcesFound {
    fn text(&self) -> String {
        let mut out = String::new();
        let [fx, fy, mz] = self.asked;
        let _ = writeln!(
            out,
            "contact forces applying F = ({fx}, {fy}), M = {mz} (Lemma, eq. 4)"
        );
        let _ = writeln!(
            out,
            "  k = {} (any k > {} works)",
            polygrasp::geometry::Fixed(self.k, 6),
            polygrasp::geometry::Fixed(self.k_min, 6)
        );
        let row = |label: &str, p: &ForcesPair| {
            let cells: Vec<String> = p
                .normal_forces
                .iter()
                .zip(&p.tangential_forces)
                .enumerate()
                .map(|(i, (a, d))| {
                    format!(
                        "{}: a {} d {}",
                        i + 1,
                        polygrasp::geometry::Fixed(*a, 6),
                        polygrasp::geometry::Fixed(*d, 6)
                    )
                })
                .collect();
            format!("  {label:<13} {}\n", cells.join("   "))
        };
        out.push_str(&row(
            "forces",
            &ForcesPair {
                normal_forces: self.normal_forces.clone(),
                tangential_forces: self.tangential_forces.clone(),
            },
        ));
        out.push_str(&row("particular", &self.particular));
        out.push_str(&row("internal", &self.internal));
        out.push_str(&row("min squeeze", &self.min_squeeze));
        let [wx, wy, wm] = self.applied;
        let _ = writeln!(
            out,
            "  applied wrench ({}, {}, {})",
            polygrasp::geometry::Fixed(wx, 9),
            polygrasp::geometry::Fixed(wy, 9),
            polygrasp::geometry::Fixed(wm, 9)
        );
        out
    }
}
