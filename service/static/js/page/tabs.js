// The tabs of the page: one panel shown at a time, and what each part of the page does when its
// tab is shown (``onShown``).

const hooks = {};

export function onShown(name, fn) {
  hooks[name] = fn;
}

export function showTab(name) {
  for (const b of document.querySelectorAll(".tab")) {
    if (b.dataset.tab === name) b.setAttribute("aria-current", "page");
    else b.removeAttribute("aria-current");
  }
  for (const p of document.querySelectorAll(".tab-panel")) p.hidden = p.id !== `tab-${name}`;
  window.scrollTo(0, 0); // a new view starts at its top (RUN is at the bottom of the form)
  hooks[name]?.();
}

for (const b of document.querySelectorAll(".tab")) b.addEventListener("click", () => showTab(b.dataset.tab));
