//! The GLSL, HLSL and WGSL snippets: (1) a small interpreter, written here for the subset of the
//! languages the generator emits, runs `shlight_radiance`, `shlight_irradiance` and
//! `shlight_diffuse` and compares them with our reconstruction and a brute-force irradiance;
//! (2) the real compilers validate them: `glslangValidator` (GLSL 3.30, GLSL ES 3.00, and HLSL
//! through its HLSL front end) and `naga` (WGSL), each skipped with a note when not installed.
mod common;
use common::*;
use shlight_export::shader::{read_snippet, Storage};
use shlight_export::{export, ExportOptions, Target, MAX_SHADER_LMAX};
use shlight_sh::ShCoeffs;
use std::collections::HashMap;
use std::f64::consts::PI;
use std::path::PathBuf;
use std::process::Command;

// ------------------------------------------------------------------------------------------------
// A tiny interpreter: scalars, 3-vectors and arrays; + − * / with scalar broadcast; calls to
// normalize, vector constructors and the snippet's own functions (with `out` parameters).

#[derive(Clone, Debug)]
enum V {
    S(f64),
    V3([f64; 3]),
    A(Vec<f64>),
    A3(Vec<[f64; 3]>),
}

impl V {
    fn s(&self) -> f64 {
        match self {
            V::S(x) => *x,
            o => panic!("expected a scalar, got {o:?}"),
        }
    }
    fn v3(&self) -> [f64; 3] {
        match self {
            V::V3(v) => *v,
            V::S(x) => [*x; 3],
            o => panic!("expected a vector, got {o:?}"),
        }
    }
}

fn binop(a: V, b: V, op: char) -> V {
    let f = |x: f64, y: f64| match op {
        '+' => x + y,
        '-' => x - y,
        '*' => x * y,
        '/' => x / y,
        _ => unreachable!(),
    };
    match (&a, &b) {
        (V::S(x), V::S(y)) => V::S(f(*x, *y)),
        _ => {
            let (p, q) = (a.v3(), b.v3());
            V::V3([f(p[0], q[0]), f(p[1], q[1]), f(p[2], q[2])])
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
enum Tok {
    Num(f64),
    Id(String),
    Sym(char),
}

fn tokenize(s: &str) -> Vec<Tok> {
    let c: Vec<char> = s.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < c.len() {
        let ch = c[i];
        if ch.is_whitespace() {
            i += 1;
        } else if ch.is_ascii_digit() || (ch == '.' && i + 1 < c.len() && c[i + 1].is_ascii_digit()) {
            let st = i;
            while i < c.len() && (c[i].is_ascii_digit() || c[i] == '.' || c[i] == 'e' || c[i] == 'E' || ((c[i] == '-' || c[i] == '+') && (c[i - 1] == 'e' || c[i - 1] == 'E'))) {
                i += 1;
            }
            let t: String = c[st..i].iter().collect();
            out.push(Tok::Num(t.parse().unwrap_or_else(|_| panic!("bad number {t}"))));
        } else if ch.is_ascii_alphabetic() || ch == '_' {
            let st = i;
            while i < c.len() && (c[i].is_ascii_alphanumeric() || c[i] == '_') {
                i += 1;
            }
            let mut t: String = c[st..i].iter().collect();
            // Generic type arguments (`vec3<f32>`, `array<f32, 9>`) are part of the name.
            if i < c.len() && c[i] == '<' && (t == "vec3" || t == "array") {
                let st2 = i;
                let mut depth = 0;
                while i < c.len() {
                    if c[i] == '<' {
                        depth += 1;
                    } else if c[i] == '>' {
                        depth -= 1;
                        if depth == 0 {
                            i += 1;
                            break;
                        }
                    }
                    i += 1;
                }
                t.push_str(&c[st2..i].iter().collect::<String>());
            }
            out.push(Tok::Id(t));
        } else {
            out.push(Tok::Sym(ch));
            i += 1;
        }
    }
    out
}

struct Func {
    /// (name, is_out)
    params: Vec<(String, bool)>,
    body: Vec<String>,
}

struct Interp {
    funcs: HashMap<String, Func>,
    globals: HashMap<String, V>,
}

struct Parser<'a> {
    t: &'a [Tok],
    p: usize,
}

impl Interp {
    fn new(target: Target, text: &str) -> Self {
        let lines: Vec<&str> = text.lines().collect();
        let mut funcs = HashMap::new();
        let mut k = 0;
        while k < lines.len() {
            let l = lines[k];
            let is_fn = l.ends_with('{') && l.contains('(') && !l.starts_with(' ') && !l.contains('=');
            if is_fn {
                let open = l.find('(').unwrap();
                let close = l.rfind(')').unwrap();
                let head = l[..open].trim();
                let name = head.split_whitespace().last().unwrap().to_string();
                let params = l[open + 1..close]
                    .split(',')
                    .filter(|p| !p.trim().is_empty())
                    .map(|p| {
                        let p = p.trim();
                        let is_out = p.starts_with("out ");
                        let pname = if target == Target::Wgsl {
                            p.split(':').next().unwrap().trim().to_string()
                        } else {
                            p.split('[').next().unwrap().split_whitespace().last().unwrap().to_string()
                        };
                        (pname, is_out)
                    })
                    .collect();
                let mut body = Vec::new();
                k += 1;
                while lines[k] != "}" {
                    body.push(lines[k].trim().to_string());
                    k += 1;
                }
                funcs.insert(name, Func { params, body });
            }
            k += 1;
        }
        // The array's values: its initializer, or for a uniform the values the application uploads
        // (listed in the snippet's comment).
        let snip = read_snippet(target, text).expect("snippet parses");
        let mut globals = HashMap::new();
        globals.insert(snip.array, V::A3(snip.values));
        Interp { funcs, globals }
    }

    fn call(&self, name: &str, args: Vec<V>) -> (Option<V>, HashMap<String, V>) {
        let f = self.funcs.get(name).unwrap_or_else(|| panic!("no function {name}"));
        assert_eq!(f.params.len(), args.len(), "{name}");
        let mut env: HashMap<String, V> = HashMap::new();
        for ((p, _), a) in f.params.iter().zip(args) {
            env.insert(p.clone(), a);
        }
        for line in &f.body {
            let stmt = line.split("//").next().unwrap().trim().trim_end_matches(';').trim();
            if stmt.is_empty() {
                continue;
            }
            if let Some(e) = stmt.strip_prefix("return ") {
                return (Some(self.eval_str(e, &mut env)), env);
            }
            // Array declarations: `float b[9]` / `var b: array<f32, 9>`.
            if let Some(rest) = stmt.strip_prefix("var ").filter(|r| r.contains(": array<")) {
                let name = rest.split(':').next().unwrap().trim();
                let n: usize = rest.split(',').nth(1).unwrap().trim_end_matches('>').trim().parse().unwrap();
                env.insert(name.into(), V::A(vec![0.0; n]));
                continue;
            }
            if stmt.starts_with("float ") && stmt.ends_with(']') && !stmt.contains('=') {
                let decl = &stmt[6..];
                let name = decl.split('[').next().unwrap().trim();
                let n: usize = decl.split('[').nth(1).unwrap().trim_end_matches(']').parse().unwrap();
                env.insert(name.into(), V::A(vec![0.0; n]));
                continue;
            }
            if let Some((lhs, rhs)) = stmt.split_once(" += ") {
                let v = self.eval_str(rhs, &mut env);
                let old = env.get(lhs.trim()).cloned().unwrap_or_else(|| panic!("{lhs} undefined"));
                env.insert(lhs.trim().into(), binop(old, v, '+'));
                continue;
            }
            if let Some((lhs, rhs)) = stmt.split_once(" = ") {
                let v = self.eval_str(rhs, &mut env);
                let lhs = lhs.trim();
                if let Some((arr, idx)) = lhs.strip_suffix(']').and_then(|l| l.split_once('[')) {
                    let i: usize = idx.parse().unwrap();
                    match env.get_mut(arr) {
                        Some(V::A(a)) => a[i] = v.s(),
                        _ => panic!("{arr} is not a declared array"),
                    }
                } else {
                    let name = lhs.split_whitespace().last().unwrap();
                    env.insert(name.into(), v);
                }
                continue;
            }
            // An expression statement (a call with out parameters).
            self.eval_str(stmt, &mut env);
        }
        (None, env)
    }

    fn eval_str(&self, s: &str, env: &mut HashMap<String, V>) -> V {
        let toks = tokenize(s);
        let mut p = Parser { t: &toks, p: 0 };
        let v = self.expr(&mut p, env);
        assert_eq!(p.p, toks.len(), "trailing tokens in '{s}'");
        v
    }

    fn expr(&self, p: &mut Parser, env: &mut HashMap<String, V>) -> V {
        let mut v = self.term(p, env);
        while let Some(Tok::Sym(c @ ('+' | '-'))) = p.t.get(p.p).cloned() {
            p.p += 1;
            let r = self.term(p, env);
            v = binop(v, r, c);
        }
        v
    }

    fn term(&self, p: &mut Parser, env: &mut HashMap<String, V>) -> V {
        let mut v = self.unary(p, env);
        while let Some(Tok::Sym(c @ ('*' | '/'))) = p.t.get(p.p).cloned() {
            p.p += 1;
            let r = self.unary(p, env);
            v = binop(v, r, c);
        }
        v
    }

    fn unary(&self, p: &mut Parser, env: &mut HashMap<String, V>) -> V {
        if p.t.get(p.p) == Some(&Tok::Sym('-')) {
            p.p += 1;
            let v = self.unary(p, env);
            return binop(V::S(0.0), v, '-');
        }
        self.postfix(p, env)
    }

    fn postfix(&self, p: &mut Parser, env: &mut HashMap<String, V>) -> V {
        let mut v = self.primary(p, env);
        loop {
            match p.t.get(p.p) {
                Some(Tok::Sym('.')) => {
                    let comp = match &p.t[p.p + 1] {
                        Tok::Id(c) => c.clone(),
                        t => panic!("bad member {t:?}"),
                    };
                    p.p += 2;
                    if comp == "xyz" {
                        v = V::V3(v.v3());
                    } else {
                        let k = ["x", "y", "z"].iter().position(|c| *c == comp).expect("x, y or z");
                        v = V::S(v.v3()[k]);
                    }
                }
                Some(Tok::Sym('[')) => {
                    p.p += 1;
                    let i = self.expr(p, env).s() as usize;
                    assert_eq!(p.t[p.p], Tok::Sym(']'));
                    p.p += 1;
                    v = match v {
                        V::A(a) => V::S(a[i]),
                        V::A3(a) => V::V3(a[i]),
                        o => panic!("cannot index {o:?}"),
                    };
                }
                _ => return v,
            }
        }
    }

    fn primary(&self, p: &mut Parser, env: &mut HashMap<String, V>) -> V {
        let t = p.t[p.p].clone();
        p.p += 1;
        match t {
            Tok::Num(x) => V::S(x),
            Tok::Sym('(') => {
                let v = self.expr(p, env);
                assert_eq!(p.t[p.p], Tok::Sym(')'));
                p.p += 1;
                v
            }
            Tok::Id(name) if p.t.get(p.p) == Some(&Tok::Sym('(')) => {
                p.p += 1;
                let mut args = Vec::new();
                let mut arg_names = Vec::new();
                while p.t[p.p] != Tok::Sym(')') {
                    arg_names.push(match &p.t[p.p] {
                        Tok::Id(n) => Some(n.clone()),
                        _ => None,
                    });
                    args.push(self.expr(p, env));
                    if p.t[p.p] == Tok::Sym(',') {
                        p.p += 1;
                    }
                }
                p.p += 1;
                match name.as_str() {
                    "normalize" => {
                        let v = args[0].v3();
                        let m = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
                        V::V3([v[0] / m, v[1] / m, v[2] / m])
                    }
                    "vec3" | "float3" | "vec3<f32>" => match args.len() {
                        1 => V::V3([args[0].s(); 3]),
                        3 => V::V3([args[0].s(), args[1].s(), args[2].s()]),
                        n => panic!("vector constructor with {n} arguments"),
                    },
                    _ => {
                        let (ret, callee_env) = self.call(&name, args);
                        let f = &self.funcs[&name];
                        for ((param, is_out), an) in f.params.iter().zip(arg_names) {
                            if *is_out {
                                env.insert(an.expect("out argument is a variable"), callee_env[param].clone());
                            }
                        }
                        ret.unwrap_or(V::S(0.0))
                    }
                }
            }
            Tok::Id(name) => env
                .get(&name)
                .or_else(|| self.globals.get(&name))
                .cloned()
                .unwrap_or_else(|| panic!("undefined {name}")),
            t => panic!("unexpected {t:?}"),
        }
    }
}

const SHADERS: [Target; 3] = [Target::Glsl, Target::Hlsl, Target::Wgsl];

/// Every variant: constant or uniform storage, raw or pre-scaled, default or own prefix.
fn variants() -> Vec<ExportOptions> {
    let mut out = Vec::new();
    for storage in [Storage::Constant, Storage::Uniform] {
        for prescaled in [false, true] {
            for name in [None, Some("probe_2")] {
                out.push(ExportOptions { storage, prescaled, name: name.map(String::from), ..Default::default() });
            }
        }
    }
    out
}

#[test]
fn interpreted_snippets_evaluate_radiance_irradiance_and_diffuse() {
    for lmax in 0..=MAX_SHADER_LMAX {
        let c = random_rgb(lmax, 100 + lmax as u64);
        for t in SHADERS {
            for o in variants() {
                let p = o.name.clone().unwrap_or("shlight".into());
                let text = export(t, &radiance_file(c.clone()), &o).unwrap().text;
                let it = Interp::new(t, &text);
                let what = format!("{t} lmax {lmax} {:?} prescaled {} name {p}", o.storage, o.prescaled);
                let mut want = [0.0; 3];
                for (k, d) in random_dirs(40, lmax as u64).into_iter().enumerate() {
                    // Unnormalized input: the snippet normalizes.
                    let s = 0.5 + k as f64 * 0.1;
                    let arg = V::V3([d[0] * s, d[1] * s, d[2] * s]);
                    if o.prescaled {
                        assert!(!it.funcs.contains_key(&format!("{p}_radiance")), "{what}: a pre-scaled snippet has no radiance");
                    } else {
                        c.eval(d, &mut want);
                        let got = it.call(&format!("{p}_radiance"), vec![arg.clone()]).0.unwrap().v3();
                        assert!(max_rel(&got, &want, 1.0) < 1e-12, "{what} radiance {got:?} vs {want:?}");
                    }
                    // The brute-force irradiance integrates the whole radiance, band 3 included.
                    let e = brute_irradiance(&c, d);
                    let got = it.call(&format!("{p}_irradiance"), vec![arg.clone()]).0.unwrap().v3();
                    assert!(max_rel(&got, &e, 1.0) < 1e-11, "{what} irradiance {got:?} vs {e:?}");
                    let albedo = [0.2, 0.5, 0.9];
                    let got = it.call(&format!("{p}_diffuse"), vec![arg, V::V3(albedo)]).0.unwrap().v3();
                    let diff: Vec<f64> = (0..3).map(|k| albedo[k] * e[k] / PI).collect();
                    assert!(max_rel(&got, &diff, 1.0) < 1e-11, "{what} diffuse");
                }
            }
        }
    }
}

#[test]
fn prescaled_lmax2_is_the_polynomial_form_of_unity_and_cmgen() {
    // s_i = Â_l/π · K_i · L_i with Sloan's K (conventions.md): 1/(2√π), 1/√(3π), √15/(8√π),
    // √5/(16√π), √15/(16√π) (the Unity factors without the frame flip), on p = 1, y, z, x, xy,
    // yz, 3z²−1, xz, x²−y².
    let c = random_rgb(2, 5);
    let text = export(Target::Glsl, &radiance_file(c.clone()), &ExportOptions { prescaled: true, ..Default::default() }).unwrap().text;
    let s = read_snippet(Target::Glsl, &text).unwrap();
    assert!(s.prescaled && s.array == "SHLIGHT_PRESCALED_COEFFS");
    let sq = f64::sqrt;
    let k = [1.0 / (2.0 * sq(PI)), 1.0 / sq(3.0 * PI), sq(15.0) / (8.0 * sq(PI)), sq(5.0) / (16.0 * sq(PI)), sq(15.0) / (16.0 * sq(PI))];
    let f = [k[0], k[1], k[1], k[1], k[2], k[2], k[3], k[2], k[4]];
    for (i, fi) in f.iter().enumerate() {
        for ch in 0..3 {
            assert!((s.values[i][ch] - fi * c.get(i, ch)).abs() < 1e-15, "i {i}");
        }
    }
    for want in ["b[6] = (-1.0e0 + z2 * 3.0e0);", "b[4] = 5.0e-1 * s2;", "b[8] = 1.0e0 * c2;", "b[7] = 1.0e0 * z * c1;"] {
        assert!(text.contains(want), "missing {want}:\n{text}");
    }
}

#[test]
fn bad_prefixes_are_refused() {
    let f = radiance_file(random_rgb(1, 3));
    for bad in ["", "1sky", "sky light", "sky__a", "sky_", "gl_sky", "GL_Sky", "probe\"x\"", "_sky", "s\u{e9}"] {
        let e = export(Target::Wgsl, &f, &ExportOptions { name: Some(bad.into()), ..Default::default() }).unwrap_err();
        assert!(e.to_string().contains("cannot prefix shader identifiers"), "{bad:?}: {e}");
    }
    // The same names are fine for the JSON targets (a display name there).
    assert!(export(Target::ThreeJs, &f, &ExportOptions { name: Some("sky light".into()), ..Default::default() }).is_ok());
    let t = export(Target::Hlsl, &f, &ExportOptions { name: Some("Studio_2".into()), ..Default::default() }).unwrap().text;
    assert!(t.contains("float3 Studio_2_irradiance(float3 n)") && t.contains("STUDIO_2_COEFFS"));
}

// ------------------------------------------------------------------------------------------------
// Real compilers.

fn tool(name: &str) -> bool {
    Command::new(name).arg("--version").output().map(|o| o.status.success()).unwrap_or(false)
}

fn scratch(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("shlight-export-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The expression a fragment shader returns for one snippet of prefix `p`: every function it has.
fn uses(t: Target, p: &str, prescaled: bool) -> String {
    let (v3, half) = match t {
        Target::Glsl => ("vec3", "vec3(0.5)"),
        Target::Hlsl => ("float3", "float3(0.5, 0.5, 0.5)"),
        _ => ("vec3<f32>", "vec3<f32>(0.5)"),
    };
    let _ = v3;
    let radiance = if prescaled { String::new() } else { format!("{p}_radiance(dir) + ") };
    format!("{radiance}{p}_irradiance(dir) + {p}_diffuse(dir, {half})")
}

/// A fragment shader around `snippets` (source text) that returns the sum of `body` terms.
fn fragment(t: Target, snippets: &str, body: &str, es: bool) -> String {
    match t {
        Target::Glsl => {
            let head = if es { "#version 300 es\nprecision highp float;\n" } else { "#version 330 core\n" };
            format!("{head}{snippets}\nin vec3 dir;\nout vec4 color;\nvoid main() {{\n    color = vec4({body}, 1.0);\n}}\n")
        }
        Target::Hlsl => format!("{snippets}\nfloat4 main(float3 dir : TEXCOORD0) : SV_Target {{\n    return float4({body}, 1.0);\n}}\n"),
        _ => format!("{snippets}\n@fragment\nfn main(@location(0) dir: vec3<f32>) -> @location(0) vec4<f32> {{\n    return vec4<f32>({body}, 1.0);\n}}\n"),
    }
}

/// Wrap a default-named raw snippet in a fragment shader that calls all three functions.
fn wrap(t: Target, snippet: &str, es: bool) -> String {
    fragment(t, snippet, &uses(t, "shlight", false), es)
}

/// Run the validator on `source`; Ok(()) when it accepts, Err(log) when it rejects.
fn validate(t: Target, source: &str, dir: &std::path::Path, tag: &str) -> Result<(), String> {
    let (file, mut cmd) = match t {
        Target::Glsl => {
            let f = dir.join(format!("{tag}.frag"));
            let mut c = Command::new("glslangValidator");
            c.arg(&f);
            (f, c)
        }
        Target::Hlsl => {
            let f = dir.join(format!("{tag}.hlsl"));
            let mut c = Command::new("glslangValidator");
            c.args(["-D", "-V", "-e", "main", "-S", "frag", "-o"]).arg(dir.join(format!("{tag}.spv"))).arg(&f);
            (f, c)
        }
        _ => {
            let f = dir.join(format!("{tag}.wgsl"));
            let mut c = Command::new("naga");
            c.arg(&f);
            (f, c)
        }
    };
    std::fs::write(&file, source).unwrap();
    let out = cmd.output().expect("validator runs");
    if out.status.success() {
        Ok(())
    } else {
        Err(format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr)))
    }
}

fn check_compiles(t: Target, tool_name: &str) {
    if !tool(tool_name) {
        println!("note: {tool_name} not found; skipping {t} validation (apt-get install glslang-tools / cargo install naga-cli)");
        return;
    }
    let dir = scratch(t.name());
    // A broken snippet must be rejected: the validator really checks what we hand it.
    let c = random_rgb(2, 1);
    let good = export(t, &radiance_file(c), &ExportOptions::default()).unwrap().text;
    let broken = good.replacen("b[3] = ", "b[3] = undefined_symbol + ", 1);
    assert!(validate(t, &wrap(t, &broken, false), &dir, "broken").is_err(), "{tool_name} accepted a broken {t} snippet");
    let es_variants: &[bool] = if t == Target::Glsl { &[false, true] } else { &[false] };
    // Per lmax, one shader holding every variant (each its own prefix, the first the default
    // one, and for WGSL uniforms its own binding) and using every function of each.
    for lmax in 0..=MAX_SHADER_LMAX {
        let c: ShCoeffs = random_rgb(lmax, 7 + lmax as u64);
        let (mut snippets, mut body) = (String::new(), Vec::new());
        for (k, o) in variants().into_iter().enumerate() {
            let name = if k == 0 { None } else { Some(format!("v{k}")) };
            let o = ExportOptions { lmax: Some(lmax), name: name.clone(), wgsl_binding: (o.storage == Storage::Uniform && t == Target::Wgsl).then_some((0, k as u32)), ..o };
            snippets.push_str(&export(t, &radiance_file(c.clone()), &o).unwrap().text);
            snippets.push('\n');
            body.push(uses(t, name.as_deref().unwrap_or("shlight"), o.prescaled));
        }
        for &es in es_variants {
            let src = fragment(t, &snippets, &body.join(" + "), es);
            if let Err(log) = validate(t, &src, &dir, &format!("l{lmax}{}", if es { "es" } else { "" })) {
                panic!("{tool_name} rejected the {t} snippets (lmax {lmax}, es {es}):\n{log}\n{src}");
            }
        }
    }
    // Two probes in one shader: snippets with different names, concatenated (and, for WGSL
    // uniforms, different bindings), one constant raw, one uniform pre-scaled; then the reverse.
    for (a, b) in [(Storage::Constant, Storage::Uniform), (Storage::Uniform, Storage::Constant)] {
        let sky = ExportOptions { name: Some("sky".into()), storage: a, ..Default::default() };
        let studio = ExportOptions { name: Some("studio".into()), storage: b, prescaled: true, wgsl_binding: Some((0, 1)), ..Default::default() };
        let s1 = export(t, &radiance_file(random_rgb(3, 11)), &sky).unwrap().text;
        let s2 = export(t, &radiance_file(random_rgb(2, 12)), &studio).unwrap().text;
        let body = format!("{} + {}", uses(t, "sky", false), uses(t, "studio", true));
        for &es in es_variants {
            let src = fragment(t, &format!("{s1}\n{s2}"), &body, es);
            if let Err(log) = validate(t, &src, &dir, &format!("two{es}")) {
                panic!("{tool_name} rejected two {t} snippets in one shader:\n{log}\n{src}");
            }
        }
        // The same prefix twice is a redefinition, which the compiler must refuse (so the test
        // above would catch a prefix that failed to reach some identifier).
        let twice = fragment(t, &format!("{s1}\n{s1}"), &uses(t, "sky", false), false);
        assert!(validate(t, &twice, &dir, "twice").is_err(), "{tool_name} accepted one {t} snippet twice");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn glsl_compiles_with_glslang() {
    check_compiles(Target::Glsl, "glslangValidator");
}

#[test]
fn hlsl_compiles_with_glslang() {
    check_compiles(Target::Hlsl, "glslangValidator");
}

#[test]
fn wgsl_validates_with_naga() {
    check_compiles(Target::Wgsl, "naga");
}

#[test]
fn wgsl_structure() {
    // Checked without naga too: the declarations a WGSL module needs, and no GLSL/HLSL-isms.
    let text = export(Target::Wgsl, &radiance_file(random_rgb(3, 2)), &ExportOptions::default()).unwrap().text;
    for want in [
        "const SHLIGHT_LMAX: i32 = 3;",
        "const SHLIGHT_COEFFS: array<vec3<f32>, 16> = array<vec3<f32>, 16>(",
        "fn shlight_basis(d: vec3<f32>) -> array<f32, 16> {",
        "fn shlight_radiance(dir: vec3<f32>) -> vec3<f32> {",
        "fn shlight_irradiance(n: vec3<f32>) -> vec3<f32> {",
        "fn shlight_diffuse(n: vec3<f32>, albedo: vec3<f32>) -> vec3<f32> {",
    ] {
        assert!(text.contains(want), "missing {want}");
    }
    let code: String = text.lines().filter(|l| !l.trim_start().starts_with("//")).collect::<Vec<_>>().join("\n");
    for bad in ["float ", "float3", "vec3(", "out ", "static "] {
        assert!(!code.contains(bad), "WGSL contains {bad:?}");
    }
    let opens = code.matches('{').count();
    assert_eq!(opens, code.matches('}').count());
    assert_eq!(code.matches('(').count(), code.matches(')').count());
}
