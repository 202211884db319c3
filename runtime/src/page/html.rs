//! `swing.html`: the page's shell with the scene, three.js and the page's module embedded.

use serde_json::Value;

/// The three.js release embedded (`runtime/assets/three/`, from the npm package `three`).
pub const THREE_VERSION: &str = "0.170.0";

const SHELL: &str = include_str!("../../assets/page/swing.html");
const SWING: &str = include_str!("../../assets/page/swing.js");
const THREE: &str = include_str!("../../assets/three/three.module.min.js");
const ORBIT_CONTROLS: &str = include_str!("../../assets/three/OrbitControls.js");
const THREE_LICENCE: &str = include_str!("../../assets/three/LICENSE");

/// JSON safe inside a `<script>` element: every `<` escaped, so that no `</script>` or
/// `<!--` in a name can end or change the element.
fn script_json(scene: &Value) -> String {
    serde_json::to_string(scene).expect("JSON values serialise").replace('<', "\\u003c")
}

/// The page for `scene` (from [`super::scene`]), titled `title`.
pub fn page(scene: &Value, title: &str) -> String {
    let escaped: String = title
        .chars()
        .map(|c| match c {
            '<' => "&lt;".to_owned(),
            '>' => "&gt;".to_owned(),
            '&' => "&amp;".to_owned(),
            c => c.to_string(),
        })
        .collect();
    // Filled in this order, the large embedded texts last, so that no placeholder is looked
    // for inside them.
    SHELL
        .replace("{{TITLE}}", &format!("swingsim: {escaped}"))
        .replace("{{HEADING}}", &escaped)
        .replace("{{THREE_VERSION}}", THREE_VERSION)
        .replace("{{THREE_LICENCE}}", THREE_LICENCE)
        .replace("{{SCENE}}", &script_json(scene))
        .replace("{{ORBIT_CONTROLS}}", ORBIT_CONTROLS)
        .replace("{{SWING}}", SWING)
        .replace("{{THREE}}", THREE)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The embedded texts must not end their `<script>` or comment early.
    #[test]
    fn embedded_texts_cannot_end_their_elements() {
        for (name, text) in [("three", THREE), ("controls", ORBIT_CONTROLS), ("page", SWING)] {
            let lower = text.to_lowercase();
            assert!(!lower.contains("</script") && !lower.contains("<!--"), "{name}");
        }
        assert!(!THREE_LICENCE.contains("--"), "the licence sits in a comment");
        assert!(
            THREE.contains(&format!("const t=\"{}\"", THREE_VERSION.split('.').nth(1).unwrap()))
        );
    }

    #[test]
    fn names_cannot_break_out_of_the_scene() {
        let scene = serde_json::json!({ "name": "</script><script>alert(1)</script>" });
        let page = page(&scene, "<b>");
        assert_eq!(page.matches("</script>").count(), SHELL.matches("</script>").count());
        assert!(page.contains("<title>swingsim: &lt;b&gt;</title>"));
    }
}
