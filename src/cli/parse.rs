//! Reading the process's arguments: clap's derive, with values that begin with a minus sign
//! read as values.

/// The command line's definition, with every option that takes one value reading a value
/// that begins with a minus sign as that value (`--friction -0.1` is a number, not an
/// unknown option), so that each value reaches its option's own check.
pub fn command() -> clap::Command {
    fn hyphens(cmd: clap::Command) -> clap::Command {
        let cmd = cmd.mut_subcommands(hyphens);
        let ids: Vec<clap::Id> = cmd
            .get_arguments()
            .filter(|a| takes_one_value(a))
            .map(|a| a.get_id().clone())
            .collect();
        ids.into_iter()
            .fold(cmd, |c, id| c.mut_arg(id, |a| a.allow_hyphen_values(true)))
    }
    hyphens(<super::Cli as clap::CommandFactory>::command())
}

/// An option (not a positional) that takes exactly one value when given; one whose value is
/// optional (`--over-range [N]`) must not swallow the next option.
fn takes_one_value(a: &clap::Arg) -> bool {
    !a.is_positional()
        && a.get_action().takes_values()
        && a.get_num_args().is_none_or(|r| r.min_values() >= 1)
}

/// Parses the process's arguments with [`command`].
pub fn parse() -> Result<super::Cli, clap::Error> {
    let matches = command().try_get_matches()?;
    <super::Cli as clap::FromArgMatches>::from_arg_matches(&matches)
}

#[cfg(test)]
mod tests {
    /// Every option of every command that takes a value reads "-0.1" as its value: the
    /// parse may fail for what else is missing, never for an unknown "-0" argument.
    #[test]
    fn every_option_takes_a_negative_number() {
        let top = super::command();
        let mut checked = 0;
        for sub in top.get_subcommands() {
            for arg in sub.get_arguments().filter(|a| super::takes_one_value(a)) {
                let Some(long) = arg.get_long() else { continue };
                let flag = format!("--{long}");
                let result =
                    super::command().try_get_matches_from(["statics", sub.get_name(), &flag, "-0.1"]);
                if let Err(e) = result {
                    assert!(
                        e.kind() != clap::error::ErrorKind::UnknownArgument,
                        "statics {} {flag} -0.1: {e}",
                        sub.get_name()
                    );
                }
                checked += 1;
            }
        }
        assert!(checked > 100, "only {checked} options walked");
    }
}
