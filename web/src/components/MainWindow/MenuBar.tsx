import { useEffect, useRef, useState } from "react";

export interface MenuItem {
  label: string;
  onSelect: () => void;
  disabled?: boolean;
  shortcut?: string;
}

export interface Menu {
  label: string;
  items: MenuItem[];
}

/** The main window's menu bar: File, Calibration, Preferences, Help. */
export function MenuBar({ menus }: { menus: Menu[] }) {
  const [open, setOpen] = useState<string | null>(null);
  const bar = useRef<HTMLDivElement>(null);
  useEffect(() => {
    if (open === null) return;
    const close = (e: MouseEvent) => {
      if (!bar.current?.contains(e.target as Node)) setOpen(null);
    };
    document.addEventListener("mousedown", close);
    return () => document.removeEventListener("mousedown", close);
  }, [open]);
  useEffect(() => {
    if (open === null) return;
    bar.current?.querySelector<HTMLElement>(`[data-menu="${open}"] [role=menuitem]:not([disabled])`)?.focus();
  }, [open]);
  return (
    <div ref={bar} role="menubar" aria-label="Main menu" className="menubar">
      {menus.map((menu) => (
        <div
          key={menu.label}
          className="menu"
          data-menu={menu.label}
          onKeyDown={(e) => {
            if (e.key === "Escape") setOpen(null);
            if (e.key === "ArrowDown" || e.key === "ArrowUp") {
              e.preventDefault();
              const items = [...(e.currentTarget.querySelectorAll<HTMLElement>("[role=menu] [role=menuitem]:not([disabled])"))];
              const at = items.indexOf(document.activeElement as HTMLElement);
              const next = e.key === "ArrowDown" ? (at + 1) % items.length : (at - 1 + items.length) % items.length;
              items[next]?.focus();
            }
          }}
        >
          <button
            role="menuitem"
            aria-haspopup="menu"
            aria-expanded={open === menu.label}
            className="menu-title"
            onClick={() => setOpen(open === menu.label ? null : menu.label)}
            onMouseEnter={() => open !== null && setOpen(menu.label)}
          >
            {menu.label}
          </button>
          {open === menu.label && (
            <div role="menu" aria-label={menu.label} className="menu-items">
              {menu.items.map((item) => (
                <button
                  key={item.label}
                  role="menuitem"
                  disabled={item.disabled}
                  onClick={() => {
                    setOpen(null);
                    item.onSelect();
                  }}
                >
                  <span>{item.label}</span>
                  {item.shortcut && <kbd>{item.shortcut}</kbd>}
                </button>
              ))}
            </div>
          )}
        </div>
      ))}
    </div>
  );
}
