//! The values of every variable of one instance, checked against the generated table.
//!
//! The FMI layer writes parameters and inputs here (after checking causality, variability,
//! range and finiteness); the model reads them and writes its outputs and calculated
//! parameters back. Lookups go through the value reference (a binary search in the sorted
//! table), once per communication step, never per integrator substep.

use super::variables::{ModelDescription, Start, VarType, Variable};
use serde::{Deserialize, Serialize};

/// The value of one variable.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

impl Value {
    fn initial(var: &Variable) -> Value {
        match (var.var_type, var.start) {
            (VarType::Real, Start::Real(x)) => Value::Real(x),
            (VarType::Real, _) => Value::Real(0.0),
            (VarType::Integer | VarType::Enumeration, Start::Integer(i)) => Value::Integer(i),
            (VarType::Integer | VarType::Enumeration, _) => Value::Integer(0),
            (VarType::Boolean, Start::Boolean(b)) => Value::Boolean(b),
            (VarType::Boolean, _) => Value::Boolean(false),
            (VarType::String, Start::String(s)) => Value::String(s.to_string()),
            (VarType::String, _) => Value::String(String::new()),
        }
    }
}

/// Misuse of the store by model code: a value reference the table does not have, or the
/// wrong type. The generated `vr::` constants make this a programming error, reported as a
/// value (never a panic) so that it reaches the importer's log.
#[derive(Debug, Clone, PartialEq)]
pub struct StoreError(pub String);

impl std::fmt::Display for StoreError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for StoreError {}

/// Values of all variables of one model instance.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct VariableStore {
    #[serde(skip, default = "empty_description")]
    description: Option<&'static ModelDescription>,
    values: Vec<Value>,
    /// Position in `values` of every value reference ([`NO_VARIABLE`] where the model has none):
    /// an O(1) lookup for the per-step reads and writes instead of a binary search (a model writes
    /// a few hundred outputs per fmi2DoStep). Derived from the description, never serialized.
    #[serde(skip)]
    index: Vec<u32>,
}

/// Entry of `VariableStore::index` for a value reference no variable has.
const NO_VARIABLE: u32 = u32::MAX;

/// The position of every value reference in the description's variable table.
fn index_by_value_reference(description: &ModelDescription) -> Vec<u32> {
    let largest = description
        .variables
        .iter()
        .map(|v| v.value_reference)
        .max()
        .unwrap_or(0);
    let mut index = vec![NO_VARIABLE; largest as usize + 1];
    for (i, v) in description.variables.iter().enumerate() {
        if let Some(slot) = index.get_mut(v.value_reference as usize) {
            *slot = i as u32;
        }
    }
    index
}

fn empty_description() -> Option<&'static ModelDescription> {
    None
}

impl VariableStore {
    /// A store holding every variable's start value.
    pub fn new(description: &'static ModelDescription) -> VariableStore {
        VariableStore {
            description: Some(description),
            values: description.variables.iter().map(Value::initial).collect(),
            index: index_by_value_reference(description),
        }
    }

    /// Re-attaches the table after deserialization and checks that the values fit it.
    pub fn attach(&mut self, description: &'static ModelDescription) -> Result<(), StoreError> {
        if self.values.len() != description.variables.len() {
            return Err(StoreError(format!(
                "state holds {} variables, model {} declares {}",
                self.values.len(),
                description.model_identifier,
                description.variables.len()
            )));
        }
        for (value, var) in self.values.iter().zip(description.variables) {
            if std::mem::discriminant(value) != std::mem::discriminant(&Value::initial(var)) {
                return Err(StoreError(format!(
                    "state holds a value of the wrong type for variable '{}'",
                    var.name
                )));
            }
        }
        self.description = Some(description);
        self.index = index_by_value_reference(description);
        Ok(())
    }

    /// The table this store follows.
    pub fn description(&self) -> Result<&'static ModelDescription, StoreError> {
        self.description
            .ok_or_else(|| StoreError("variable store has no model description".into()))
    }

    fn slot(&self, vr: u32) -> Result<(usize, &'static Variable), StoreError> {
        let d = self.description()?;
        let found = self
            .index
            .get(vr as usize)
            .and_then(|&i| d.variables.get(i as usize).map(|v| (i as usize, v)));
        found.ok_or_else(|| {
            StoreError(format!(
                "model {} has no variable with value reference {vr}",
                d.model_identifier
            ))
        })
    }

    /// The variable with value reference `vr`.
    pub fn variable(&self, vr: u32) -> Result<&'static Variable, StoreError> {
        self.slot(vr).map(|(_, v)| v)
    }

    /// Current value of variable `vr`.
    pub fn value(&self, vr: u32) -> Result<&Value, StoreError> {
        let (i, var) = self.slot(vr)?;
        self.values
            .get(i)
            .ok_or_else(|| StoreError(format!("no value stored for '{}'", var.name)))
    }

    /// Replaces the value of `vr`; the caller has checked type, causality and range.
    pub fn put(&mut self, vr: u32, value: Value) -> Result<(), StoreError> {
        let (i, var) = self.slot(vr)?;
        let slot = self
            .values
            .get_mut(i)
            .ok_or_else(|| StoreError(format!("no value stored for '{}'", var.name)))?;
        if std::mem::discriminant(slot) != std::mem::discriminant(&value) {
            return Err(StoreError(format!(
                "variable '{}' is {:?}, not {:?}",
                var.name, var.var_type, value
            )));
        }
        *slot = value;
        Ok(())
    }

    /// The stored Real of `vr`, if `vr` names a Real variable (the hot path of
    /// [`Self::real`] and [`Self::set_real`]: every output, every fmi2DoStep and fmi2GetReal).
    #[inline]
    fn real_slot(&mut self, vr: u32) -> Option<&mut f64> {
        let i = *self.index.get(vr as usize)?;
        match self.values.get_mut(i as usize)? {
            Value::Real(x) => Some(x),
            _ => None,
        }
    }

    /// Real value of `vr`.
    #[inline]
    pub fn real(&self, vr: u32) -> Result<f64, StoreError> {
        let fast = self
            .index
            .get(vr as usize)
            .and_then(|&i| self.values.get(i as usize));
        if let Some(Value::Real(x)) = fast {
            return Ok(*x);
        }
        match self.value(vr)? {
            Value::Real(x) => Ok(*x),
            _ => Err(self.wrong_type(vr, "Real")),
        }
    }

    /// Integer (or Enumeration) value of `vr`.
    pub fn integer(&self, vr: u32) -> Result<i32, StoreError> {
        match self.value(vr)? {
            Value::Integer(x) => Ok(*x),
            _ => Err(self.wrong_type(vr, "Integer")),
        }
    }

    /// Boolean value of `vr`.
    pub fn boolean(&self, vr: u32) -> Result<bool, StoreError> {
        match self.value(vr)? {
            Value::Boolean(x) => Ok(*x),
            _ => Err(self.wrong_type(vr, "Boolean")),
        }
    }

    /// String value of `vr`.
    pub fn string(&self, vr: u32) -> Result<&str, StoreError> {
        match self.value(vr)? {
            Value::String(x) => Ok(x),
            _ => Err(self.wrong_type(vr, "String")),
        }
    }

    /// Sets the Real `vr` (model side: outputs, calculated parameters).
    #[inline]
    pub fn set_real(&mut self, vr: u32, x: f64) -> Result<(), StoreError> {
        if let Some(slot) = self.real_slot(vr) {
            *slot = x;
            return Ok(());
        }
        // Not a Real (or no such variable): the general path says which.
        self.put(vr, Value::Real(x))
    }

    /// Sets the Integer `vr` (model side).
    pub fn set_integer(&mut self, vr: u32, x: i32) -> Result<(), StoreError> {
        self.put(vr, Value::Integer(x))
    }

    /// Sets the Boolean `vr` (model side).
    pub fn set_boolean(&mut self, vr: u32, x: bool) -> Result<(), StoreError> {
        self.put(vr, Value::Boolean(x))
    }

    fn wrong_type(&self, vr: u32, wanted: &str) -> StoreError {
        let name = self.variable(vr).map(|v| v.name).unwrap_or("?");
        StoreError(format!(
            "variable '{name}' (vr {vr}) is not of type {wanted}"
        ))
    }

    /// Iterates over (variable, value) pairs in value-reference order.
    pub fn iter(&self) -> impl Iterator<Item = (&'static Variable, &Value)> {
        self.description
            .map(|d| d.variables)
            .unwrap_or(&[])
            .iter()
            .zip(self.values.iter())
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::generated::{gear_bearing, vehicle_track};

    /// Oracle: the description's own binary search (`ModelDescription::index_of`), a second
    /// method. Every value reference of both models finds its variable through the store's direct
    /// table, at the same position; references no variable has (0, the gaps between them, one
    /// past the largest, u32::MAX) are errors naming the reference; a store that went through
    /// serialization finds them again once re-attached.
    #[test]
    fn direct_lookup_matches_the_binary_search() {
        for description in [&gear_bearing::DESCRIPTION, &vehicle_track::DESCRIPTION] {
            let store = VariableStore::new(description);
            let mut largest = 0;
            for var in description.variables {
                let (i, found) = store.slot(var.value_reference).unwrap();
                assert_eq!(Some(i), description.index_of(var.value_reference));
                assert_eq!(found.name, var.name);
                largest = largest.max(var.value_reference);
            }
            let unused = (0..=largest + 1)
                .chain([u32::MAX])
                .filter(|&vr| description.index_of(vr).is_none());
            let mut count = 0;
            for vr in unused {
                let message = store.slot(vr).unwrap_err().to_string();
                assert!(
                    message.contains(&format!("value reference {vr}")),
                    "{message}"
                );
                count += 1;
            }
            assert!(count >= 2, "{}", description.model_identifier);

            let text = serde_json::to_string(&store).unwrap();
            let mut restored: VariableStore = serde_json::from_str(&text).unwrap();
            assert!(restored.slot(largest).is_err(), "no table before attach");
            restored.attach(description).unwrap();
            for var in description.variables {
                assert_eq!(
                    restored.slot(var.value_reference).unwrap().0,
                    store.slot(var.value_reference).unwrap().0
                );
            }
        }
    }
}
