#![no_main]
//! Any text as a spec, read entry by entry (`statics::spec::read`) and parsed whole by the
//! YAML library: never a panic, and the two agree. Where the whole parse refuses the text,
//! so does the entry-by-entry read; where it accepts it, the read gives the same defaults
//! and the same entries in order (or refuses it for what `read` checks beyond the YAML: no
//! entries, a name with a control character).
use libfuzzer_sys::fuzz_target;
use statics::spec::Spec;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let whole: statics::Result<Spec> = statics::load::yaml::deserialize(text, "fuzz.yaml");
    let read = statics::spec::read(text, "fuzz.yaml");
    match (whole, read) {
        (Err(_), Err(_)) => {}
        (Err(e), Ok(_)) => panic!("read accepted a spec the whole parse refuses: {e}"),
        (Ok(w), Err(_)) => {
            let checked = w.queries.is_empty() || w.queries.iter().any(|e| e.name.chars().any(char::is_control));
            assert!(checked, "read refused a spec the whole parse accepts: {w:?}");
        }
        (Ok(mut w), Ok((head, pending))) => {
            let entries: Vec<String> = w.queries.drain(..).map(|e| format!("{e:?}")).collect();
            assert_eq!(format!("{w:?}"), format!("{head:?}"), "the defaults differ");
            let read: Vec<String> = pending
                .into_iter()
                .map(|p| format!("{:?}", p.entry("fuzz.yaml").expect("a checked entry parses")))
                .collect();
            assert_eq!(entries, read, "the entries differ");
        }
    }
});
