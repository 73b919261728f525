//! How a loader names the tool point when the user does not: the conventional names that
//! robot descriptions give their end-effector frames, and the nearest names for a tip that
//! does not exist. Format-neutral: URDF links, MJCF bodies and sites alike.

/// End-effector names that URDF descriptions use, most specific first (after `tool0`, which
/// the URDF loader takes first).
pub const URDF_NAMES: [&str; 5] = ["end_effector_link", "ee_link", "tcp", "tool_frame", "flange"];

/// End-effector names of MJCF models: Menagerie's flange site first.
pub const MJCF_NAMES: [&str; 4] = ["attachment_site", "tool0", "pinch_site", "tcp"];

/// Whether `name` is the conventional `wanted`: equal to it, or ending in `_` plus it
/// (`panda_hand_tcp`, `r_gripper_tool_frame`), ignoring case.
pub fn is_named(name: &str, wanted: &str) -> bool {
    let name = name.to_ascii_lowercase();
    name == wanted || name.strip_suffix(wanted).is_some_and(|head| head.ends_with('_'))
}

/// The first of `order` that some of `names` carry, with every name that carries it (more
/// than one is a tie for the caller to report).
pub fn first_conventional<'n>(
    names: &[&'n str],
    order: &[&'static str],
) -> Option<(&'static str, Vec<&'n str>)> {
    order.iter().find_map(|wanted| {
        let mut hits: Vec<&str> = names.iter().copied().filter(|n| is_named(n, wanted)).collect();
        hits.sort_unstable();
        hits.dedup();
        (!hits.is_empty()).then_some((*wanted, hits))
    })
}

/// Movable joints at most between a hand and its fingertips: a link that tied leaves all
/// hang from through no more is their hand, and the likely tool link; through more (a torso
/// and two arms) it is not.
pub const FINGER_JOINTS: usize = 3;

/// Whether the link that tied leaves share, with `above_common` movable joints above it,
/// is a hand for leaves with `above_leaves` each (see [`FINGER_JOINTS`]).
pub fn is_hand(above_common: usize, above_leaves: usize) -> bool {
    above_common > 0 && above_leaves.saturating_sub(above_common) <= FINGER_JOINTS
}

/// Up to three of `names` nearest to `asked` (ignoring case, hyphens and underscores),
/// within a few typing slips or sharing its text; for "did you mean" in messages.
pub fn nearest<'n>(asked: &str, names: impl IntoIterator<Item = &'n str>) -> Vec<&'n str> {
    let fold = |s: &str| -> Vec<char> {
        s.chars()
            .filter(|c| !matches!(c, '-' | '_' | ' '))
            .flat_map(char::to_lowercase)
            .collect()
    };
    let want = fold(asked);
    let want_text: String = want.iter().collect();
    let mut scored: Vec<(usize, &str)> = names
        .into_iter()
        .filter_map(|n| {
            let have = fold(n);
            let d = edit_distance(&want, &have);
            let contains = want.len() >= 3 && have.iter().collect::<String>().contains(&want_text);
            (d <= 2.max(have.len() / 4) || contains).then_some((if contains { 0 } else { d }, n))
        })
        .collect();
    scored.sort_unstable();
    scored.dedup_by(|a, b| a.1 == b.1);
    scored.into_iter().take(3).map(|(_, n)| n).collect()
}

/// Levenshtein distance.
pub(crate) fn edit_distance(a: &[char], b: &[char]) -> usize {
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.iter().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let here = (prev + usize::from(ca != cb)).min(row[j] + 1).min(row[j + 1] + 1);
            prev = row[j + 1];
            row[j + 1] = here;
        }
    }
    row[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conventional_names_match_whole_words_at_the_end() {
        assert!(is_named("panda_hand_tcp", "tcp"));
        assert!(is_named("link_TCP", "tcp"));
        assert!(is_named("r_gripper_tool_frame", "tool_frame"));
        assert!(is_named("end_effector_link", "end_effector_link"));
        assert!(!is_named("tcpx", "tcp"));
        assert!(!is_named("mytcp", "tcp"));
        let names = ["bracelet_link", "end_effector_link", "tool_frame"];
        assert_eq!(
            first_conventional(&names, &URDF_NAMES),
            Some(("end_effector_link", vec!["end_effector_link"]))
        );
        let pr2 = ["r_gripper_tool_frame", "l_gripper_tool_frame", "base_link"];
        assert_eq!(
            first_conventional(&pr2, &URDF_NAMES),
            Some(("tool_frame", vec!["l_gripper_tool_frame", "r_gripper_tool_frame"]))
        );
        assert_eq!(first_conventional(&["a", "b"], &URDF_NAMES), None);
    }

    #[test]
    fn near_names_are_suggested() {
        let names = ["attachment_site", "wrist_3_link", "forearm_link"];
        assert_eq!(nearest("atachment_site", names), vec!["attachment_site"]);
        assert_eq!(nearest("wrist3_link", names), vec!["wrist_3_link"]);
        assert_eq!(nearest("forearm", names), vec!["forearm_link"]);
        assert!(nearest("gripper", names).is_empty());
    }
}
