//! Whole CSV files of measurements (`estimate-mass --measurements`) and sensor readings
//! (`sensor-calibrate --measurements`), read into numbers.

#[allow(clippy::wildcard_imports)]
use super::*;

/// The named columns of every record of CSV text (named `shown` in messages), as numbers,
/// with the file's line in every error; `needs` says what the header should hold.
/// The first `robot.dof()` names are the joint values q1..qn, which the header may give by
/// the joints' names instead.
fn numeric_rows(
    text: &str,
    shown: &str,
    robot: &Robot,
    names: &[String],
    needs: &str,
) -> Result<Vec<Vec<f64>>> {
    let mut reader = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .from_reader(Capped::new(text.as_bytes(), MAX_LINE_BYTES));
    let header = reader
        .headers()
        .map_err(|e| Error::input(format!("{shown}: {e}")))?
        .clone();
    let n = robot.dof();
    let by_name = super::columns::joint_columns(&header, robot, shown)?;
    let cols: Vec<usize> = names
        .iter()
        .enumerate()
        .map(|(k, name)| {
            let found = match &by_name {
                Some(cols) if k < n => Some(cols[k]),
                _ => header.iter().position(|h| h == name),
            };
            found.ok_or_else(|| {
                Error::input(format!("{shown}: no column '{name}' (the header needs {needs})"))
            })
        })
        .collect::<Result<_>>()?;
    let mut out = Vec::new();
    let mut record = csv::StringRecord::new();
    loop {
        let next = reader.position().byte();
        match reader.read_record(&mut record) {
            Ok(true) => {}
            Ok(false) => break,
            Err(e) => {
                let line = reader.get_mut().line_at(next + 1);
                return Err(Error::input(format!("{shown}:{line}: {e}")));
            }
        }
        let line = record_line(&mut reader, &record);
        let at = format!("{shown}:{line}");
        let row = cols
            .iter()
            .zip(names)
            .map(|(c, name)| values::number(&at, name, record.get(*c).unwrap_or("")))
            .collect::<Result<_>>()?;
        out.push(row);
    }
    if out.is_empty() {
        return Err(Error::input(format!(
            "{shown}: the file holds a header but no measurements"
        )));
    }
    Ok(out)
}

/// Weighing measurements from CSV text (named `shown` in messages): columns q1..qn (in
/// `unit`) and tau1..taun by name, one row per pose; other columns are ignored.
pub fn measurements_from_csv(
    robot: &Robot,
    text: &str,
    shown: &str,
    unit: AngleUnit,
) -> Result<Vec<Measured>> {
    let n = robot.dof();
    let names: Vec<String> = (1..=n)
        .map(|i| format!("q{i}"))
        .chain((1..=n).map(|i| format!("tau{i}")))
        .collect();
    let needs = format!("q1..q{n} (or the joint names) and tau1..tau{n}");
    numeric_rows(text, shown, robot, &names, &needs)?
        .into_iter()
        .map(|row| {
            Ok(Measured {
                joints: Joints::given(robot, row[..n].to_vec(), unit)?,
                tau: row[n..].to_vec(),
            })
        })
        .collect()
}

/// Joint values (internal units) and sensor readings, one of each per pose.
pub type Readings = (Vec<Vec<f64>>, Vec<Vec<f64>>);

/// Force/torque sensor readings from CSV text: columns q1..qn (in `unit`) and the task
/// components' wrench names (`fx..mz`), one row per pose. Returns the joint values
/// (internal units) and the readings.
pub fn readings_from_csv(robot: &Robot, text: &str, shown: &str, unit: AngleUnit) -> Result<Readings> {
    let n = robot.dof();
    let wrench = robot
        .task_space
        .components()
        .iter()
        .map(|c| c.wrench_name().to_string());
    let names: Vec<String> = (1..=n).map(|i| format!("q{i}")).chain(wrench).collect();
    let needs = format!(
        "q1..q{n} (or the joint names) and {}",
        robot.task_space.wrench_names()
    );
    let rows = numeric_rows(text, shown, robot, &names, &needs)?;
    let qs = rows.iter().map(|r| unit.to_internal(robot, &r[..n])).collect();
    let readings = rows.iter().map(|r| r[n..].to_vec()).collect();
    Ok((qs, readings))
}

/// Configurations from CSV text: columns q1..qn (or the joint names) in `unit`, one row per
/// configuration, other columns ignored. Returns them in internal units.
pub fn configurations_from_csv(
    robot: &Robot,
    text: &str,
    shown: &str,
    unit: AngleUnit,
) -> Result<Vec<Vec<f64>>> {
    let n = robot.dof();
    let names: Vec<String> = (1..=n).map(|i| format!("q{i}")).collect();
    let needs = format!("q1..q{n} (or the joint names)");
    Ok(numeric_rows(text, shown, robot, &names, &needs)?
        .into_iter()
        .map(|row| unit.to_internal(robot, &row))
        .collect())
}
