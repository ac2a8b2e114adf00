// Writes a .joints file of the four-bar of examples/fourbar (crank a, coupler b, rocker c, ground
// d) for `steps` crank angles over a full turn, in one assembly mode: the coupler-rocker joint C
// is the intersection of the circles of radius b about the crank tip and c about D.
//   node fourbar_path.cjs OUT.joints [steps]
const fs = require('fs');
const [a, b, c, d] = [1, 3.2, 2.4, 3];
const steps = Number(process.argv[3] || 60);
const lines = [];
for (let i = 0; i < steps; ++i) {
  const theta = (2 * Math.PI * i) / steps;
  const B = [a * Math.cos(theta), a * Math.sin(theta)];
  const D = [d, 0];
  const dx = D[0] - B[0], dy = D[1] - B[1];
  const e = Math.hypot(dx, dy);
  const along = (b * b - c * c + e * e) / (2 * e);
  const h = Math.sqrt(b * b - along * along);
  const C = [B[0] + (along * dx - h * dy) / e, B[1] + (along * dy + h * dx) / e];
  const phi = Math.atan2(C[1] - B[1], C[0] - B[0]);  // coupler direction
  const psi = Math.atan2(C[1] - D[1], C[0] - D[0]);  // rocker direction (from D to C)
  lines.push([theta, phi - theta, psi - phi, -psi].map((v) => v.toFixed(12)).join(' '));
}
fs.writeFileSync(process.argv[2], lines.join('\n') + '\n');
