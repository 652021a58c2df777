//! The whole pipeline on structured random models: a typed random aircraft (stations, box
//! layout, materials, tanks, point masses, mass cases, speeds, explicit cases) built with
//! `arbitrary`, then validate → envelope → loads → sizing. Asserts: no panic anywhere, and for
//! a model that validation accepts, the analysis either refuses it with a message that is not
//! a non-finite result, or returns only finite numbers (see `pipeline_model.rs`).
#![no_main]
use libfuzzer_sys::fuzz_target;
#[path = "pipeline_model.rs"]
mod pipeline_model;

fuzz_target!(|data: &[u8]| pipeline_model::check(data));
