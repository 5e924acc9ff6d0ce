//! Prints a Wageningen B-series offset file: `cargo run -p propeller-geom --example
//! bseries_toml -- Z EAR PD D`.

use propeller_geom::Propeller;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.len() != 4 {
        return Err("usage: bseries_toml Z EAR PD D".into());
    }
    let p = Propeller::wageningen_b(
        args[0].parse()?,
        args[1].parse()?,
        args[2].parse()?,
        args[3].parse()?,
    )?;
    print!("{}", p.to_toml_string());
    Ok(())
}
