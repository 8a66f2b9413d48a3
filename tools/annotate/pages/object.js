// One object: its renders with the axes, each symmetry beside its rotated copy, and the review
// actions, each on a key. A save names the revision it edits; a stale one is refused (409) and
// said so here.
"use strict";

const name = decodeURIComponent(location.pathname.replace(/^\/object\//, ""));
const api = "/api/objects/" + encodeURIComponent(name);
const reviewer = document.getElementById("reviewer");
let revision = null;
let current = null;

reviewer.value = localStorage.getItem("ov9d-reviewer") || "reviewer";
reviewer.addEventListener("change", () => localStorage.setItem("ov9d-reviewer", reviewer.value));

function say(message, isError) {
  const el = document.getElementById("message");
  el.textContent = message;
  el.className = isError ? "error" : "ok";
}

function img(src, alt) {
  const el = document.createElement("img");
  el.src = src;
  el.alt = alt;
  return el;
}

function show(data) {
  current = data;
  const a = data.annotation;
  revision = a.revision;
  document.title = "ov9d — " + a.name;
  document.getElementById("name").textContent = a.name;
  document.getElementById("position").textContent = `${data.position} of ${data.total}`;
  document.getElementById("category").textContent = data.category;
  document.getElementById("status").textContent = a.status;
  document.getElementById("status-by").textContent = a.status_by || "—";
  document.getElementById("class").textContent = a.class;
  document.getElementById("flags").textContent = [a.approximate ? "approximate" : "",
    a.proposal && a.proposal.texture_breaks ? "texture breaks it" : ""].filter(Boolean).join(", ");
  document.getElementById("note").textContent = a.note || "";
  document.getElementById("views").src = `${api}/views.png?r=${a.revision}`;
  const checks = document.getElementById("checks");
  checks.replaceChildren();
  data.checks.forEach((label, k) => {
    const fig = document.createElement("figure");
    const caption = document.createElement("figcaption");
    caption.textContent = `${k + 1}. ${label}`;
    fig.append(caption, img(`${api}/checks/${k}/rotated.png?r=${a.revision}`, "moved by it"),
               img(`${api}/checks/${k}/difference.png?r=${a.revision}`, "difference"));
    checks.append(fig);
  });
  const body = document.querySelector("#proposal tbody");
  body.replaceChildren();
  for (const ax of (a.proposal ? a.proposal.axes : [])) {
    const row = document.createElement("tr");
    for (const v of [ax.axis.map((x) => x.toFixed(3)).join(", "),
                     ax.order === 0 ? "continuous" : ax.order + "-fold",
                     ax.shape_score.toFixed(4), ax.far_score.toFixed(3), ax.color_score.toFixed(3),
                     [ax.approximate ? "approximate" : "", ax.texture_breaks ? "texture breaks it" : ""]
                       .filter(Boolean).join(", ")]) {
      const td = document.createElement("td");
      td.textContent = v;
      row.append(td);
    }
    body.append(row);
  }
}

async function load() {
  const response = await fetch(api);
  const data = await response.json();
  if (!response.ok) return say(data.error, true);
  show(data);
}

async function save(review) {
  review.by = reviewer.value || "reviewer";
  const response = await fetch(api, {
    method: "PUT",
    headers: {"Content-Type": "application/json", "If-Match": `"${revision}"`},
    body: JSON.stringify(review),
  });
  const data = await response.json();
  if (!response.ok) {
    say("Not saved: " + data.error, true);
    return false;
  }
  await load();  // the checks follow the saved symmetries
  say(`Saved: ${data.annotation.status} (revision ${data.annotation.revision}).`, false);
  return true;
}

function axisRow(axis, order, flip) {
  const row = document.createElement("div");
  row.className = "axis-row";
  const inputs = axis.map((v, i) => {
    const input = document.createElement("input");
    input.className = "axis-" + "xyz"[i];
    input.size = 6;
    input.value = Number(v).toFixed(4);
    return input;
  });
  const select = document.createElement("select");
  select.className = "order";
  select.add(new Option("continuous", "0"));
  for (let n = 2; n <= 12; ++n) select.add(new Option(n + "-fold", String(n)));
  select.value = String(order);
  const flipBox = document.createElement("input");
  flipBox.type = "checkbox";
  flipBox.className = "flip";
  flipBox.checked = flip;
  const flipLabel = document.createElement("label");
  flipLabel.append(flipBox, " flip");
  const remove = document.createElement("button");
  remove.type = "button";
  remove.textContent = "remove";
  remove.addEventListener("click", () => row.remove());
  row.append("axis ", ...inputs, " order ", select, flipLabel, remove);
  return row;
}

function openEdit() {
  const form = document.getElementById("edit-form");
  const axes = document.getElementById("axes");
  axes.replaceChildren();
  // The current symmetries (the server's reading of them), not the original proposal, so a
  // second edit starts from the first.
  for (const ax of current.axes) axes.append(axisRow(ax.axis, ax.order, ax.flip));
  if (!current.axes.length) axes.append(axisRow([0, 0, 1], 0, false));
  document.getElementById("approximate").checked = !!current.annotation.approximate;
  form.hidden = false;
}

async function submitEdit() {
  const axes = [...document.querySelectorAll(".axis-row")].map((row) => {
    const order = Number(row.querySelector(".order").value);
    const axis = {axis: ["x", "y", "z"].map((c) => Number(row.querySelector(".axis-" + c).value)), order};
    if (order === 0) axis.flip = row.querySelector(".flip").checked;
    return axis;
  });
  if (axes.some((a) => !a.axis.every(Number.isFinite)))
    return say("Not saved: every axis needs three numbers.", true);
  // The form stays open until the save went through, so a refused edit is not lost.
  if (await save({action: "edit", edit: {axes, approximate: document.getElementById("approximate").checked}}))
    document.getElementById("edit-form").hidden = true;
}

function go(which) {
  if (current) location.href = "/object/" + encodeURIComponent(current[which]);
}

document.getElementById("accept").addEventListener("click", () => save({action: "accept"}));
document.getElementById("reject").addEventListener("click", () => save({action: "reject"}));
document.getElementById("edit").addEventListener("click", openEdit);
document.getElementById("save").addEventListener("click", submitEdit);
document.getElementById("cancel").addEventListener("click", () => (document.getElementById("edit-form").hidden = true));
document.getElementById("add-axis").addEventListener("click", () => document.getElementById("axes").append(axisRow([1, 0, 0], 2, false)));
document.getElementById("prev").addEventListener("click", () => go("prev"));
document.getElementById("next").addEventListener("click", () => go("next"));
document.addEventListener("keydown", (e) => {
  const editing = !document.getElementById("edit-form").hidden;
  if (e.key === "Escape") return (document.getElementById("edit-form").hidden = true);
  // In a field, keys type; Ctrl+S saves the edit from anywhere.
  if (editing && e.key === "s" && e.ctrlKey) { e.preventDefault(); submitEdit(); return; }
  if (["INPUT", "SELECT"].includes(e.target.tagName)) return;
  if (editing) {
    if (e.key === "s") { e.preventDefault(); submitEdit(); }
    return;
  }
  const actions = {a: () => save({action: "accept"}), r: () => save({action: "reject"}),
                   e: openEdit, n: () => go("next"), ArrowRight: () => go("next"),
                   p: () => go("prev"), ArrowLeft: () => go("prev")};
  if (actions[e.key]) { e.preventDefault(); actions[e.key](); }
});
load();
