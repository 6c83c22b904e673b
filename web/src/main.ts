// petriplan studio front end (placeholder; the real editor follows).
import { View3D } from "./view3d";
import { mountFly } from "./fly";

export { View3D, mountFly };
document.getElementById("app")?.append("petriplan studio");
