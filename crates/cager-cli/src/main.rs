fn main() {
    println!("cager");
}
