//! Flash-size probe: builds `Remus100<f32>` and takes one RK4 step of its Euler-angle form, on
//! bare metal (`thumbv7em-none-eabihf`, Cortex-M4F, single-precision FPU). `flash_size.sh`
//! links it and reports the size of `.text` and the soft-float double-precision helpers
//! (`__aeabi_d*`) it pulls in: any of those means `f64` work leaked into the `f32` path.
#![no_std]
#![no_main]

use core::hint::black_box;

use marine_core::Environment;
use marine_core::integrators::rk4;
use marine_core::models::remus100::Remus100;
use marine_core::simulation::ZeroOrderHold;
use nalgebra::{SVector, Vector3};

use marine_core::nalgebra;

/// One RK4 step of `dt` (s) of the REMUS 100 (Euler-angle state `x = [η; ν]`, 12 numbers)
/// under the input `u = [δ_r (rad), δ_s (rad), n (rad/s)]`, in place. Returns 0 on success and
/// 1 when the model or the step reports an error (the state is then unchanged).
#[unsafe(no_mangle)]
pub extern "C" fn remus100_rk4_step(x: &mut [f32; 12], u: &[f32; 3], dt: f32) -> i32 {
    let Ok(auv) = Remus100::<f32>::new(Environment::default()) else {
        return 1;
    };
    let model = auv.euler();
    let mut sys = ZeroOrderHold::new(&model, Vector3::from(*u));
    match rk4(&mut sys, 0.0, &SVector::<f32, 12>::from(*x), dt) {
        Ok(next) => {
            x.copy_from_slice(next.as_slice());
            0
        }
        Err(_) => 1,
    }
}

/// The entry point the linker keeps: calls the probe on opaque data so nothing is folded away.
#[unsafe(no_mangle)]
pub extern "C" fn _start() -> ! {
    let mut x = black_box([0.0f32; 12]);
    let u = black_box([0.05f32, 0.0, 100.0]);
    loop {
        black_box(remus100_rk4_step(&mut x, &u, black_box(0.02)));
    }
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    loop {}
}
