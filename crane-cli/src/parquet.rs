//! A sweep's table as Parquet: in, a [`Table`] and the JSON that describes it; out, the bytes of
//! one Parquet file (one row group, Snappy-compressed, every column optional so that a run
//! without a value is a null, never NaN), with the description kept as key-value metadata
//! under `crane.sweep`, so the columns' meanings travel with the data.

use crane_sim::sweep::record::Cell;
use crane_sim::sweep::record::CellKind;
use crane_sim::sweep::run::Table;
use parquet::basic::{Compression, LogicalType, Repetition, Type as Physical};
use parquet::data_type::{BoolType, ByteArray, ByteArrayType, DataType, DoubleType, Int64Type};
use parquet::file::metadata::KeyValue;
use parquet::file::properties::WriterProperties;
use parquet::file::writer::{SerializedColumnWriter, SerializedFileWriter};
use parquet::schema::types::Type;
use std::sync::Arc;

fn failed(e: parquet::errors::ParquetError) -> String {
    format!("cannot write the sweep's Parquet: {e}")
}

/// The Parquet file of `table`, described by `description`.
pub fn parquet(table: &Table, description: &serde_json::Value) -> Result<Vec<u8>, String> {
    let fields = table
        .columns
        .iter()
        .map(|c| {
            let builder = match c.kind {
                CellKind::Integer => Type::primitive_type_builder(&c.name, Physical::INT64),
                CellKind::Number => Type::primitive_type_builder(&c.name, Physical::DOUBLE),
                CellKind::Flag => Type::primitive_type_builder(&c.name, Physical::BOOLEAN),
                CellKind::Text => Type::primitive_type_builder(&c.name, Physical::BYTE_ARRAY)
                    .with_logical_type(Some(LogicalType::String)),
            };
            builder
                .with_repetition(Repetition::OPTIONAL)
                .build()
                .map(Arc::new)
        })
        .collect::<Result<Vec<_>, _>>()
        .map_err(failed)?;
    let schema = Type::group_type_builder("sweep")
        .with_fields(fields)
        .build()
        .map_err(failed)?;
    let properties = WriterProperties::builder()
        .set_compression(Compression::SNAPPY)
        .set_key_value_metadata(Some(vec![KeyValue::new(
            "crane.sweep".to_owned(),
            description.to_string(),
        )]))
        .build();
    let mut bytes = Vec::new();
    let mut writer = SerializedFileWriter::new(&mut bytes, Arc::new(schema), Arc::new(properties))
        .map_err(failed)?;
    let mut group = writer.next_row_group().map_err(failed)?;
    let mut k = 0;
    while let Some(mut column) = group.next_column().map_err(failed)? {
        let cells: Vec<&Cell> = table.rows.iter().map(|row| &row[k]).collect();
        // definition level 1: a value; 0: null
        let levels: Vec<i16> = cells.iter().map(|c| i16::from(present(c))).collect();
        match table.columns[k].kind {
            CellKind::Integer => write::<Int64Type>(&mut column, &cells, &levels, |c| match c {
                Cell::Integer(v) => *v,
                _ => None,
            }),
            CellKind::Number => write::<DoubleType>(&mut column, &cells, &levels, |c| match c {
                Cell::Number(v) => *v,
                _ => None,
            }),
            CellKind::Flag => write::<BoolType>(&mut column, &cells, &levels, |c| match c {
                Cell::Flag(v) => *v,
                _ => None,
            }),
            CellKind::Text => write::<ByteArrayType>(&mut column, &cells, &levels, |c| match c {
                Cell::Text(Some(v)) => Some(ByteArray::from(v.as_str())),
                _ => None,
            }),
        }
        .map_err(failed)?;
        column.close().map_err(failed)?;
        k += 1;
    }
    group.close().map_err(failed)?;
    writer.close().map_err(failed)?;
    Ok(bytes)
}

/// The values `value` finds among `cells` (nulls skipped), written with their definition levels.
fn write<T: DataType>(
    column: &mut SerializedColumnWriter<'_>,
    cells: &[&Cell],
    levels: &[i16],
    value: impl Fn(&Cell) -> Option<T::T>,
) -> Result<usize, parquet::errors::ParquetError> {
    let values: Vec<T::T> = cells.iter().filter_map(|c| value(c)).collect();
    column.typed::<T>().write_batch(&values, Some(levels), None)
}

fn present(cell: &Cell) -> bool {
    match cell {
        Cell::Integer(v) => v.is_some(),
        Cell::Number(v) => v.is_some(),
        Cell::Flag(v) => v.is_some(),
        Cell::Text(v) => v.is_some(),
    }
}
