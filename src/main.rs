//! `elektrail`: the ElektRail launch-and-landing toolkit's command line.
//! Exit codes and the `--json` convention: [`elektrail::cli::verdict`].

use clap::{Parser, Subcommand};
use elektrail::cli;
use elektrail::cli::verdict::{Verdict, EXIT_CODES_HELP};

#[derive(Parser)]
#[command(
    name = "elektrail",
    version,
    about = "ElektRail carriage + BLLS: paper reproduction, phase simulation, sea states",
    after_help = EXIT_CODES_HELP
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Monte Carlo landing-success campaign over a site's sea states (default: the built-in North-Sea scenario).
    #[command(after_help = EXIT_CODES_HELP)]
    Campaign(cli::campaign::CampaignArgs),
    /// Merge the shard directories of one campaign into the single run's results.
    #[command(after_help = EXIT_CODES_HELP)]
    Merge(cli::merge::MergeArgs),
    /// One coupled offshore landing: approach, synchronisation on the moving deck, capture judged, deceleration.
    #[command(after_help = EXIT_CODES_HELP)]
    Land(cli::land::LandArgs),
    /// One take-off on the (moving) deck: roll, lift-off at take-off airspeed, climb-out clearances.
    #[command(after_help = EXIT_CODES_HELP)]
    Launch(cli::launch::LaunchArgs),
    /// Tables 8–13 of the paper beside this model's values (--json for machine-readable output).
    #[command(after_help = EXIT_CODES_HELP)]
    Paper(cli::paper::PaperArgs),
    /// The shortest BLLS design within every limit (particle swarm; Pareto fronts, headwind, Table 13 floor).
    #[command(after_help = EXIT_CODES_HELP)]
    Optimise(cli::optimise::OptimiseArgs),
    /// Every model parameter: default, unit, allowed range, TOML name and FMU name.
    #[command(after_help = EXIT_CODES_HELP)]
    Params(cli::params::ParamsArgs),
    /// Simulate one phase and write its time series.
    #[command(after_help = EXIT_CODES_HELP)]
    Simulate(cli::simulate::SimulateArgs),
    /// A whole landing or take-off on the rail, on fixed ground or on a wave-driven deck.
    #[command(after_help = EXIT_CODES_HELP)]
    Run(cli::run::RunArgs),
    /// Sea state -> platform motion -> rail kinematics time series (CSV, optional plot).
    #[command(after_help = EXIT_CODES_HELP)]
    Waves(cli::waves::WavesArgs),
}

fn main() {
    elektrail::output::install_signal_cleanup();
    let cli = Cli::parse();
    // a panic (a bug) still ends through `finish`: the outputs committed
    // before it come into place as they did before the renames were held,
    // and no held temporary file is left (exit 101 as the default panic)
    let res = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| dispatch(&cli)));
    let code = match res {
        Ok(Ok(v)) => v.exit().code(),
        Ok(Err(e)) => {
            eprintln!("error: {e}");
            e.exit.code()
        }
        Err(_) => 101,
    };
    // the outputs into place together, then exit (an interrupt either came
    // before and removed them all, or is not acted on any more)
    elektrail::output::finish(code)
}

fn dispatch(cli: &Cli) -> Result<Verdict, cli::verdict::CliError> {
    match &cli.command {
        Command::Campaign(a) => cli::campaign::run(a),
        Command::Merge(a) => cli::merge::run(a),
        Command::Land(a) => cli::land::run(a),
        Command::Launch(a) => cli::launch::run(a),
        Command::Paper(a) => cli::paper::run(a),
        Command::Params(a) => cli::params::run(a),
        Command::Optimise(a) => cli::optimise::run(a),
        Command::Simulate(a) => cli::simulate::run(a),
        Command::Waves(a) => cli::waves::run(a),
        Command::Run(a) => cli::run::run(a),
    }
}
